#pragma once
/// The tracker's optical fixes of one controller, tracking/optical_<device>.csv (device 1
/// or 2): the poses its optical solver found from the base stations' sweeps alone, before
/// the tracker fused them with the controller's IMU (libsurvive publishes these beside its
/// IMU-fused pose), each with the solver's covariance. An IMU-aided filter given the
/// controller's IMU stream must take these, not the fused poses of controller_<d>.tum,
/// which already hold that IMU (docs/dataset_format.md).
/// Optional '#' comment lines (the writer names its origin in one), the header
///   t_s,x_m,y_m,z_m,qx,qy,qz,qw,c00,c01,c02,c03,c04,c05,c11,c12,...,c55
/// and one fix a line with strictly increasing stamps: the time the fix refers to (s, the
/// clock of the tracking files), T_W_H (position in m, unit quaternion within 1e-3, as in
/// a TUM file), and the upper triangle, row by row, of the symmetric positive-definite
/// 6x6 covariance of the body-frame perturbation [rho (m); phi (rad)], T_W_H_true =
/// T_W_H exp(xi) (m^2, m rad, rad^2). The reader takes the text conventions of
/// text_input.h (BOM, CRLF, '+1.5').
#include <string>
#include <vector>

#include "core/stream/pose_sample.h"

namespace camstick::io {

/// The file's text; `origin` goes into the leading comment line. Every sample must carry
/// its covariance (std::invalid_argument otherwise).
std::string format_optical_fix_csv(const std::vector<PoseSample>& fixes, const std::string& origin);

/// The fixes of `text`, each with `device` and its covariance (InputError "SOURCE:LINE:
/// ..." on a bad header, a field that is not a finite number, a wrong field count, a
/// quaternion off unit norm, a covariance that is not positive definite, or a stamp that
/// does not increase).
std::vector<PoseSample> parse_optical_fix_csv(const std::string& text, int device, const std::string& source_name);

}  // namespace camstick::io
