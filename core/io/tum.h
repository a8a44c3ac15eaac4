#pragma once
/// TUM trajectory files: one pose per line, `t tx ty tz qx qy qz qw` (s, m, unit
/// quaternion in TUM order), '#' starts a comment line. The reader takes what other tools
/// write (core/io/text_input.h: a UTF-8 BOM, CRLF, "+1.5") and normalises quaternions
/// whose norm is within kTumQuaternionNormTolerance of 1 (4 decimals give ~1e-4). It is
/// strict otherwise: a line with the wrong number of fields, a non-number, a NaN or
/// infinity, a quaternion farther from unit norm, or a timestamp not strictly after the
/// previous one is an InputError naming the file and line. The writer prints enough
/// digits to round-trip doubles.
#include <filesystem>
#include <string>
#include <vector>

#include "core/geometry/types.h"

namespace camstick {

/// A pose T_A_B with its timestamp t_s (s).
struct StampedPose {
  double t_s = 0.0;
  Pose pose = Pose::Identity();
};

using Trajectory = std::vector<StampedPose>;

/// |‖q‖ - 1| accepted (and normalised) by the reader: a quaternion rounded to 4 decimals
/// per component is off by at most 2 x 5e-5 = 1e-4; 1e-3 leaves a margin, and farther is
/// not a rotation someone meant to write.
inline constexpr double kTumQuaternionNormTolerance = 1e-3;

namespace io {

/// Parses TUM text; `source_name` is used in error messages ("FILE:LINE: ...").
Trajectory parse_tum(const std::string& text, const std::string& source_name);
/// Reads a TUM file (InputError if missing or malformed).
Trajectory read_tum(const std::filesystem::path& path);
/// Formats a trajectory as TUM text, with an optional '#' header comment.
std::string format_tum(const Trajectory& trajectory, const std::string& header_comment = "");
/// The lines before the first pose: each line of `header_comment` as a '#' comment, then
/// the column line (what format_tum starts with).
std::string format_tum_header(const std::string& header_comment);
/// Appends one pose line as format_tum writes it (t with 9 decimals, 17 significant digits,
/// the quaternion normalised with qw >= 0).
void append_tum_line(std::string& out, const StampedPose& sample);
/// Writes a TUM file atomically; throws InputError if timestamps do not increase.
void write_tum(const std::filesystem::path& path, const Trajectory& trajectory, const std::string& header_comment = "");

}  // namespace io
}  // namespace camstick
