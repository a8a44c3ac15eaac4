#pragma once
/// libsurvive recordings (`survive-cli --record FILE`, `.rec` text or `.rec.gz`): one event
/// a line, each starting with the run time in seconds and, for device events, the
/// device's codename (`WM0`, `WM1` for the wand controllers, `T20` for a tracker, ...):
///   12.345678 WM0 POSE x y z qw qx qy qz      (m; unit quaternion, scalar first)
///   12.345680 WM0 VELOCITY ...   12.3 LH_POSE ...   12.3 WM0 I ...   12.3 INFO LOG ...
/// (format of libsurvive's src/survive_recording.c; POSE values are printed "%0.6f", so
/// quaternions are normalised within kTumQuaternionNormTolerance). The importer keeps the
/// POSE lines of two named objects, as T_W_H1 and T_W_H2 with W libsurvive's world, and
/// skips and counts every other line by kind. A malformed POSE line of a named object is
/// an InputError "FILE:LINE: ...".
#include <array>
#include <filesystem>
#include <map>
#include <string>
#include <string_view>

#include "core/io/tum.h"

namespace camstick::drivers {

struct LibsurviveImport {
  std::array<Trajectory, 2> controllers;  ///< POSE lines of objects[0], objects[1] (s, m)
  long lines = 0;                         ///< lines read (empty ones included)
  /// Lines not imported, by kind: "POSE of T20", "VELOCITY", "LH_POSE", "INFO", "empty",
  /// "POSE repeated stamp" (a second POSE of an object at the same time), ...
  std::map<std::string, long> skipped;
};

/// Parses recording text; `source_name` names it in errors. InputError when a named
/// object has no POSE line (listing the objects that have some).
LibsurviveImport parse_libsurvive_recording(std::string_view text, const std::string& source_name,
                                            const std::array<std::string, 2>& objects);
/// Reads a `.rec` or `.rec.gz` file (zlib reads both) and parses it.
LibsurviveImport read_libsurvive_recording(const std::filesystem::path& path,
                                           const std::array<std::string, 2>& objects);

/// One POSE line in libsurvive's format with `digits` decimals (for fixtures and tests).
std::string format_libsurvive_pose_line(double t_s, const std::string& object, const Pose& T_W_H, int digits);

}  // namespace camstick::drivers
