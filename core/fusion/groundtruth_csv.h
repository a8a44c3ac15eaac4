#pragma once
/// groundtruth_per_image.csv, the per-image ground truth that `camstick fuse` and the live
/// node write and that export, the HIL check and other tools read back:
///   timestamp_s,image,tx,ty,tz,qx,qy,qz,qw,c00..c55,valid,status
/// T_W_C per image (s; m; TUM quaternion order), the 6x6 covariance of the body-frame
/// [rho; phi] of T_W_C row-major (m^2, rad^2), valid (1/0) and the estimate's status.
/// Invalid rows carry nan: no pose is made up. Numbers are written with 17 significant
/// digits, so a row reads back to the same doubles.
#include <string>
#include <vector>

#include "core/fusion/filter.h"
#include "core/io/dataset.h"

namespace camstick::fusion {

/// The CSV text (header and one row per image); one estimate per image.
std::string format_groundtruth_csv(const std::vector<ImageStamp>& images, const std::vector<CameraEstimate>& estimates);

/// One row read back.
struct GroundTruthRow {
  double t_s = 0.0;                            ///< image stamp (s)
  std::string image;                           ///< file name in images/
  bool valid = false;
  Pose T_W_C = Pose::Identity();               ///< identity in an invalid row
  Matrix6d covariance = Matrix6d::Zero();      ///< (m^2, rad^2); zero in an invalid row
  std::string status;                          ///< to_string(CameraEstimate::Status)
};

/// Reads the text format_groundtruth_csv writes (columns found by header name, so extra
/// columns are allowed; BOM, CRLF and '#' comment lines as every camstick reader).
/// InputError "SOURCE:LINE: ..." for a missing column, a short row, or a value that is not
/// a finite number in a valid row.
std::vector<GroundTruthRow> parse_groundtruth_csv(const std::string& text, const std::string& source);

}  // namespace camstick::fusion
