#pragma once
/// Stamped 6x6 covariances, one a line, as `camstick detect` writes them beside
/// vision/target_in_camera.tum (vision/target_in_camera_covariance.csv): the header
///   t_s,c00,c01,...,c05,c10,...,c55
/// then `t_s` (s) and the 36 row-major entries of the covariance of [rho (m); phi (rad)]
/// of the pose's body-frame perturbation (m^2, m rad, rad^2). The reader takes the text
/// conventions of text_input.h (BOM, CRLF, '+1.5') and is strict otherwise: a wrong
/// header or field count, a field that is not a finite number, a stamp that does not
/// increase, or a matrix that is not symmetric positive semi-definite is an InputError
/// "SOURCE:LINE: ...".
#include <string>
#include <utility>
#include <vector>

#include "core/geometry/types.h"

namespace camstick::io {

using StampedCovariances = std::vector<std::pair<double, Matrix6d>>;

/// The file's text (the format above; stamps to the ns, entries to 10 significant digits).
std::string format_covariance_csv(const StampedCovariances& covariances);

/// The covariances of `text` in file order.
StampedCovariances parse_covariance_csv(const std::string& text, const std::string& source_name);

}  // namespace camstick::io
