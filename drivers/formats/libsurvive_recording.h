#pragma once
/// libsurvive recordings (`survive-cli --record FILE`, `.rec` text or `.rec.gz`): one event
/// a line, each starting with the run time in seconds and, for device events, the
/// device's codename (`WM0`, `WM1` for the wand controllers, `T20` for a tracker, ...).
/// The lines read here, as src/survive_recording.c writes them (every number "%0.6f "
/// followed by a space, so a line ends in " \r\n"):
///   12.345678 WM0 POSE x y z qw qx qy qz \r\n           libsurvive's own pose solution
///   12.345678 NAME EXTERNAL_POSE x y z qw qx qy qz \n   a pose given to libsurvive from
///                                                       outside (survive_external_pose)
/// (m; unit quaternion, scalar first; quaternions are normalised within
/// kTumQuaternionNormTolerance, since 6 decimals leave ~1e-6 of norm error). Every other
/// line (VELOCITY, LH_POSE, INFO, OPTION, CONFIG, the light and IMU events, ...) is skipped
/// and counted by kind. A libsurvive built with USE_HEX_FLOAT_PRINTF prints every number
/// with "%0.6a" (hex floats, 24 significant bits): those are read too, and the import
/// says so.
///
/// The importer keeps the pose lines of two named objects, as T_W_H1 and T_W_H2 with W
/// libsurvive's world: their POSE lines, or their EXTERNAL_POSE lines when an object has
/// no POSE line (an object with both gives its POSE lines; its EXTERNAL_POSE lines are
/// skipped and counted). A malformed pose line of a named object is an InputError
/// "FILE:LINE: ...".
///
/// A recorder that was killed leaves what it wrote so far:
///   - a last line without its line end (libsurvive ends every line): it was cut, so it is
///     not imported (its numbers may be cut too) and it is reported (cut_line);
///   - a .rec.gz whose gzip stream stops before its end (no trailer, or a cut inside a
///     deflate block): zlib's gzread then returns 0 with gzerror Z_BUF_ERROR "unexpected
///     end of file"; every complete line decompressed before the cut is imported and the
///     cut is reported (stream_cut). A stream that is damaged (gzerror Z_DATA_ERROR, e.g.
///     a wrong CRC in the trailer) is refused: its lines cannot be trusted.
/// The file is read in chunks: memory holds the two trajectories, not the text.
#include <array>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>

#include "core/io/tum.h"

namespace camstick::drivers {

struct LibsurviveImport {
  std::array<Trajectory, 2> controllers;  ///< the pose lines of objects[0], objects[1] (s, m)
  std::array<std::string, 2> line_kinds;  ///< "POSE" or "EXTERNAL_POSE": what each came from
  long lines = 0;                         ///< complete lines read (empty ones included)
  /// Lines not imported, by kind: "POSE of T20", "EXTERNAL_POSE of WM0 (its POSE lines used)",
  /// "VELOCITY", "LH_POSE", "INFO", "empty", "POSE repeated stamp" (a second pose of an
  /// object at the same time), ...
  std::map<std::string, long> skipped;
  /// The last line, cut (no line end): its number and length (bytes). Not imported.
  struct CutLine {
    long number = 0;
    long bytes = 0;
  };
  std::optional<CutLine> cut_line;
  /// zlib's message when the gzip stream ended before its end ("unexpected end of file"),
  /// else empty.
  std::string stream_cut;
  /// Numbers printed as hex floats (USE_HEX_FLOAT_PRINTF) were read.
  bool hex_floats = false;
};

/// Parses recording text; `source_name` names it in errors. InputError when the two
/// objects are the same or empty, or when a named object has no pose line (listing the
/// objects that have some).
LibsurviveImport parse_libsurvive_recording(std::string_view text, const std::string& source_name,
                                            const std::array<std::string, 2>& objects);
/// Reads a `.rec` or `.rec.gz` file (zlib reads both) in chunks and parses it.
LibsurviveImport read_libsurvive_recording(const std::filesystem::path& path,
                                           const std::array<std::string, 2>& objects);

/// One pose line as libsurvive writes it ("%0.6f " per number; `kind` "POSE" ends in
/// "\r\n", "EXTERNAL_POSE" in "\n"), with `digits` decimals, or as hex floats ("%0.*a ")
/// when `hex` (for fixtures and tests).
std::string format_libsurvive_pose_line(double t_s, const std::string& object, const Pose& T_W_H, int digits,
                                        const std::string& kind = "POSE", bool hex = false);

}  // namespace camstick::drivers
