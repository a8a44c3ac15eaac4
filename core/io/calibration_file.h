#pragma once
/// The hand-eye calibration file (docs/files.md), written by `camstick calibrate` and read
/// by `camstick fuse` and the drivers:
///   T_H1_C: {t: [x, y, z], q_xyzw: [qx, qy, qz, qw]}   # metres
///   T_H2_C: {...}
///   T_W_B:  {...}                                       # when the target was estimated
///   covariance_H1_C: [36 numbers, row-major, tangent order [rho; phi], m and rad]
///   covariance_H2_C: [...]
///   samples: {used: N, rejected: N, reasons: {small_rotation: N, ...}}
///   method: "park, 20 sets of 50 ..."                   # free text
///   summary: {...}                                      # residuals; not interpreted
/// Any other key, and any duplicate key, is an InputError naming file and line.
#include <filesystem>
#include <map>
#include <optional>
#include <string>

#include "core/geometry/types.h"

namespace camstick {

struct CalibrationFile {
  Pose T_H1_C = Pose::Identity();           ///< X_1 (m)
  Pose T_H2_C = Pose::Identity();           ///< X_2 (m)
  std::optional<Pose> T_W_B;                ///< target in the world, when estimated (m)
  std::optional<Matrix6d> covariance_H1_C;  ///< body-frame [rho; phi] (m^2, rad^2)
  std::optional<Matrix6d> covariance_H2_C;
  long samples_used = 0;
  long samples_rejected = 0;
  std::map<std::string, long> rejection_reasons;  ///< reason -> count
  std::string method;                             ///< solver that produced it (free text)
};

namespace io {

/// Reads a calibration file (InputError naming file, line and key on bad content).
CalibrationFile read_calibration(const std::filesystem::path& path);
/// Formats and writes it atomically.
std::string format_calibration(const CalibrationFile& calibration);
void write_calibration(const std::filesystem::path& path, const CalibrationFile& calibration);

}  // namespace io
}  // namespace camstick
