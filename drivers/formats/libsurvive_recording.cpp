#include "drivers/formats/libsurvive_recording.h"

#include <fmt/format.h>
#include <zlib.h>

#include <cmath>
#include <sstream>
#include <vector>

#include "core/errors.h"
#include "core/geometry/se3.h"
#include "core/io/text_input.h"

namespace camstick::drivers {
namespace {

std::vector<std::string> tokens_of(const std::string& line) {
  std::istringstream fields(line);
  std::vector<std::string> tokens;
  for (std::string token; fields >> token;) tokens.push_back(token);
  return tokens;
}

/// The event kind of a line that is not a POSE: "TIME MODE LH_POSE ...", "TIME INFO ...",
/// "TIME OPTION ...", else "TIME CODENAME KIND ...".
std::string kind_of(const std::vector<std::string>& tokens) {
  if (tokens.size() < 2) return "untyped";
  if (io::parse_number(tokens[1])) return tokens.size() >= 3 ? tokens[2] : "untyped";
  if (tokens[1] == "INFO" || tokens[1] == "OPTION" || tokens.size() < 3) return tokens[1];
  return tokens[2];
}

}  // namespace

LibsurviveImport parse_libsurvive_recording(std::string_view text, const std::string& source_name,
                                            const std::array<std::string, 2>& objects) {
  LibsurviveImport out;
  std::map<std::string, long> pose_lines_by_object;
  for (const io::TextLine& line : io::split_lines(text)) {
    ++out.lines;
    const std::vector<std::string> tokens = tokens_of(line.text);
    if (tokens.empty()) {
      ++out.skipped["empty"];
      continue;
    }
    // Device events are "TIME CODENAME KIND ...", others "TIME KIND ..." (INFO, OPTION) or
    // "TIME MODE LH_POSE ...".
    const bool pose = tokens.size() >= 3 && tokens[2] == "POSE";
    if (!pose) {
      ++out.skipped[kind_of(tokens)];
      continue;
    }
    const std::string& object = tokens[1];
    ++pose_lines_by_object[object];
    int k = -1;
    for (int i = 0; i < 2; ++i) {
      if (object == objects[static_cast<size_t>(i)]) k = i;
    }
    if (k < 0) {
      ++out.skipped["POSE of " + object];
      continue;
    }
    const auto where = [&] { return fmt::format("{}:{}: ", source_name, line.number); };
    if (tokens.size() != 10) {
      throw InputError(where() + fmt::format("POSE line of {} has {} fields (expected 10: time object POSE x y z "
                                             "qw qx qy qz)",
                                             object, tokens.size()));
    }
    double v[10] = {};
    for (size_t i = 0; i < 10; ++i) {
      if (i == 1 || i == 2) continue;
      const auto value = io::parse_number(tokens[i]);
      if (!value || !std::isfinite(*value)) {
        throw InputError(where() + fmt::format("field {} is '{}' (expected a finite number)", i + 1, tokens[i]));
      }
      v[i] = *value;
    }
    const Eigen::Quaterniond q(v[6], v[7], v[8], v[9]);
    if (std::abs(q.norm() - 1.0) > kTumQuaternionNormTolerance) {
      throw InputError(where() + fmt::format("quaternion norm {:.9g} (expected 1 within {:g})", q.norm(),
                                             kTumQuaternionNormTolerance));
    }
    Trajectory& trajectory = out.controllers[static_cast<size_t>(k)];
    if (!trajectory.empty() && v[0] == trajectory.back().t_s) {
      ++out.skipped["POSE repeated stamp"];
      continue;
    }
    if (!trajectory.empty() && v[0] < trajectory.back().t_s) {
      throw InputError(where() + fmt::format("time {:.9f} before the previous POSE of {} at {:.9f} (expected "
                                             "increasing times)",
                                             v[0], object, trajectory.back().t_s));
    }
    trajectory.push_back({v[0], se3::from_tq(Eigen::Vector3d(v[3], v[4], v[5]), q.normalized())});
  }
  for (int i = 0; i < 2; ++i) {
    if (out.controllers[static_cast<size_t>(i)].empty()) {
      std::string present;
      for (const auto& [object, count] : pose_lines_by_object) present += fmt::format(" {} ({})", object, count);
      throw InputError(fmt::format("{}: no POSE line of object '{}' (expected --objects to name two of the objects "
                                   "with POSE lines:{})",
                                   source_name, objects[static_cast<size_t>(i)], present.empty() ? " none" : present));
    }
  }
  return out;
}

LibsurviveImport read_libsurvive_recording(const std::filesystem::path& path,
                                           const std::array<std::string, 2>& objects) {
  // gzread passes uncompressed files through unchanged, so one path reads .rec and .rec.gz.
  gzFile file = gzopen(path.c_str(), "rb");
  if (!file) throw InputError(path.string() + ": cannot open (missing file?)");
  std::string text;
  char buffer[1 << 16];
  for (;;) {
    const int n = gzread(file, buffer, sizeof(buffer));
    if (n < 0) {
      int code = 0;
      const std::string message = gzerror(file, &code);
      gzclose(file);
      throw InputError(path.string() + ": cannot decompress (" + message + "; expected a .rec or .rec.gz file)");
    }
    if (n == 0) break;
    text.append(buffer, static_cast<size_t>(n));
  }
  gzclose(file);
  return parse_libsurvive_recording(text, path.string(), objects);
}

std::string format_libsurvive_pose_line(double t_s, const std::string& object, const Pose& T_W_H, int digits) {
  Eigen::Quaterniond q(T_W_H.linear());
  q.normalize();
  if (q.w() < 0.0) q.coeffs() *= -1.0;
  const Eigen::Vector3d& p = T_W_H.translation();
  return fmt::format("{:.{}f} {} POSE {:.{}f} {:.{}f} {:.{}f} {:.{}f} {:.{}f} {:.{}f} {:.{}f}\r\n", t_s, digits, object,
                     p.x(), digits, p.y(), digits, p.z(), digits, q.w(), digits, q.x(), digits, q.y(), digits, q.z(),
                     digits);
}

}  // namespace camstick::drivers
