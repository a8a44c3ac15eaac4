#include "drivers/formats/libsurvive_recording.h"

#include <fmt/format.h>
#include <zlib.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <vector>

#include "core/errors.h"
#include "core/geometry/se3.h"
#include "core/io/text_input.h"

namespace camstick::drivers {
namespace {

/// libsurvive's CONFIG lines carry a device's whole JSON configuration (tens of kB); a
/// "line" beyond this is not a recording.
constexpr std::size_t kMaxLineBytes = 16u << 20;

std::vector<std::string_view> tokens_of(std::string_view line) {
  std::vector<std::string_view> tokens;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
    if (i > start) tokens.push_back(line.substr(start, i - start));
  }
  return tokens;
}

/// A number as "%0.6f" or, from a libsurvive built with USE_HEX_FLOAT_PRINTF, as "%0.6a"
/// ("-0x1.99999ap-4") prints it; `hex` is set when it was a hex float.
std::optional<double> survive_number(std::string_view token, bool& hex) {
  if (const auto decimal = io::parse_number(token)) return decimal;
  std::string_view t = token;
  const bool negative = !t.empty() && t[0] == '-';
  if (!t.empty() && (t[0] == '-' || t[0] == '+')) t.remove_prefix(1);
  if (t.size() < 3 || t[0] != '0' || (t[1] != 'x' && t[1] != 'X')) return std::nullopt;
  t.remove_prefix(2);
  if (t[0] == '-' || t[0] == '+') return std::nullopt;
  double value = 0.0;
  const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), value, std::chars_format::hex);
  if (ec != std::errc() || ptr != t.data() + t.size()) return std::nullopt;
  hex = true;
  return negative ? -value : value;
}

/// The event kind of a line that is not a pose line: "TIME MODE LH_POSE ...", "TIME INFO
/// ...", "TIME OPTION ...", else "TIME CODENAME KIND ...".
std::string kind_of(const std::vector<std::string_view>& tokens) {
  if (tokens.size() < 2) return "untyped";
  if (io::parse_number(tokens[1])) return tokens.size() >= 3 ? std::string(tokens[2]) : "untyped";
  if (tokens[1] == "INFO" || tokens[1] == "OPTION" || tokens.size() < 3) return std::string(tokens[1]);
  return std::string(tokens[2]);
}

/// Lines in, trajectories out, a chunk at a time.
class RecordingParser {
 public:
  RecordingParser(std::string source, const std::array<std::string, 2>& objects)
      : source_(std::move(source)), objects_(objects) {
    for (const std::string& o : objects_) {
      if (o.empty() || o.find_first_of(" \t\r\n") != std::string::npos) {
        throw InputError(fmt::format("{}: object name '{}' (expected a libsurvive codename such as WM0)", source_, o));
      }
    }
    if (objects_[0] == objects_[1]) {
      throw InputError(fmt::format("{}: object {} named for both controllers (expected two different objects, e.g. "
                                   "WM0,WM1)",
                                   source_, objects_[0]));
    }
  }

  void feed(std::string_view bytes) {
    if (first_chunk_) {
      bytes = io::strip_bom(bytes);
      first_chunk_ = false;
    }
    for (std::size_t end; (end = bytes.find('\n')) != std::string_view::npos; bytes.remove_prefix(end + 1)) {
      if (partial_.empty()) {
        line(bytes.substr(0, end));
      } else {
        partial_.append(bytes.substr(0, end));
        line(partial_);
        partial_.clear();
      }
    }
    partial_.append(bytes);
    if (partial_.size() > kMaxLineBytes) {
      throw InputError(fmt::format("{}:{}: a line longer than {} MB (expected a libsurvive recording)", source_,
                                   out_.lines + 1, kMaxLineBytes >> 20));
    }
  }

  long lines() const { return out_.lines; }

  LibsurviveImport finish() {
    std::string_view rest = partial_;
    if (!rest.empty() && rest.back() == '\r') rest.remove_suffix(1);
    if (!tokens_of(rest).empty()) {
      out_.cut_line = LibsurviveImport::CutLine{out_.lines + 1, static_cast<long>(partial_.size())};
    }
    for (std::size_t k = 0; k < 2; ++k) {
      const std::string& object = objects_[k];
      if (!pose_[k].empty()) {
        out_.controllers[k] = std::move(pose_[k]);
        out_.line_kinds[k] = "POSE";
        if (!external_[k].empty()) {
          out_.skipped["EXTERNAL_POSE of " + object + " (its POSE lines used)"] +=
              static_cast<long>(external_[k].size());
        }
      } else if (!external_[k].empty()) {
        out_.controllers[k] = std::move(external_[k]);
        out_.line_kinds[k] = "EXTERNAL_POSE";
      } else {
        std::string present;
        for (const auto& [name, count] : lines_by_object_) {
          present += fmt::format(" {} ({})", name, count);
        }
        throw InputError(fmt::format("{}: no POSE or EXTERNAL_POSE line of object '{}' (expected --objects to name "
                                     "two of the objects with pose lines:{})",
                                     source_, object, present.empty() ? " none" : present));
      }
    }
    return std::move(out_);
  }

 private:
  void line(std::string_view text) {
    ++out_.lines;
    if (!text.empty() && text.back() == '\r') text.remove_suffix(1);
    const std::vector<std::string_view> tokens = tokens_of(text);
    if (tokens.empty()) {
      ++out_.skipped["empty"];
      return;
    }
    const bool pose = tokens.size() >= 3 && (tokens[2] == "POSE" || tokens[2] == "EXTERNAL_POSE");
    if (!pose) {
      ++out_.skipped[kind_of(tokens)];
      return;
    }
    const std::string object(tokens[1]), kind(tokens[2]);
    const bool external = kind == "EXTERNAL_POSE";
    ++lines_by_object_[fmt::format("{} {}", object, kind)];
    int k = -1;
    for (int i = 0; i < 2; ++i) {
      if (object == objects_[static_cast<std::size_t>(i)]) k = i;
    }
    if (k < 0) {
      ++out_.skipped[kind + " of " + object];
      return;
    }
    const auto where = [&] { return fmt::format("{}:{}: ", source_, out_.lines); };
    if (tokens.size() != 10) {
      throw InputError(where() + fmt::format("{} line of {} has {} fields (expected 10: time object {} x y z qw qx qy "
                                             "qz)",
                                             kind, object, tokens.size(), kind));
    }
    double v[10] = {};
    for (std::size_t i = 0; i < 10; ++i) {
      if (i == 1 || i == 2) continue;
      const auto value = survive_number(tokens[i], out_.hex_floats);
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
    Trajectory& trajectory = (external ? external_ : pose_)[static_cast<std::size_t>(k)];
    if (!trajectory.empty() && v[0] == trajectory.back().t_s) {
      ++out_.skipped[kind + " repeated stamp"];
      return;
    }
    if (!trajectory.empty() && v[0] < trajectory.back().t_s) {
      throw InputError(where() + fmt::format("time {:.9f} before the previous {} of {} at {:.9f} (expected "
                                             "increasing times)",
                                             v[0], kind, object, trajectory.back().t_s));
    }
    trajectory.push_back({v[0], se3::from_tq(Eigen::Vector3d(v[3], v[4], v[5]), q.normalized())});
  }

  std::string source_;
  std::array<std::string, 2> objects_;
  bool first_chunk_ = true;
  std::string partial_;
  LibsurviveImport out_;
  std::array<Trajectory, 2> pose_, external_;
  std::map<std::string, long> lines_by_object_;  ///< "WM0 POSE" -> lines
};

}  // namespace

LibsurviveImport parse_libsurvive_recording(std::string_view text, const std::string& source_name,
                                            const std::array<std::string, 2>& objects) {
  RecordingParser parser(source_name, objects);
  parser.feed(text);
  return parser.finish();
}

LibsurviveImport read_libsurvive_recording(const std::filesystem::path& path,
                                           const std::array<std::string, 2>& objects) {
  if (std::filesystem::is_directory(path)) {
    throw InputError(path.string() + ": is a directory (expected a .rec or .rec.gz file)");
  }
  RecordingParser parser(path.string(), objects);
  // gzread passes uncompressed files through unchanged, so one path reads .rec and .rec.gz.
  gzFile file = gzopen(path.c_str(), "rb");
  if (!file) throw InputError(path.string() + ": cannot open (missing file?)");
  std::string stream_cut;
  std::vector<char> buffer(1 << 16);
  try {
    for (;;) {
      const int n = gzread(file, buffer.data(), static_cast<unsigned>(buffer.size()));
      if (n > 0) {
        parser.feed(std::string_view(buffer.data(), static_cast<std::size_t>(n)));
        continue;
      }
      // 0 is the end of the file, or of what a cut stream holds: gzerror tells which
      // (zlib reports a stream without its end, trailer included, as Z_BUF_ERROR).
      int code = Z_OK;
      std::string message = gzerror(file, &code);
      // zlib puts the path in front of its message; the error names the file already.
      if (message.rfind(path.string() + ": ", 0) == 0) message.erase(0, path.string().size() + 2);
      if (n == 0 && code == Z_OK) break;
      if (n == 0 && code == Z_BUF_ERROR) {
        stream_cut = message;
        break;
      }
      throw InputError(fmt::format("{}: the gzip stream is damaged ({}; zlib code {}) (expected a whole .rec.gz: the "
                                   "lines decompressed before the damage cannot be trusted)",
                                   path.string(), message, code));
    }
  } catch (...) {
    gzclose(file);
    throw;
  }
  gzclose(file);
  try {
    LibsurviveImport out = parser.finish();
    out.stream_cut = stream_cut;
    return out;
  } catch (const InputError& e) {
    if (stream_cut.empty()) throw;
    // Too little before the cut: the error says there was a cut.
    throw InputError(fmt::format("{}; the gzip stream ends early ({}) after {} complete lines", e.what(), stream_cut,
                                 parser.lines()));
  }
}

std::string format_libsurvive_pose_line(double t_s, const std::string& object, const Pose& T_W_H, int digits,
                                        const std::string& kind, bool hex) {
  Eigen::Quaterniond q(T_W_H.linear());
  q.normalize();
  if (q.w() < 0.0) q.coeffs() *= -1.0;
  const Eigen::Vector3d& p = T_W_H.translation();
  // survive_recording.c's FLT_PRINTF: every number followed by a space.
  const auto number = [&](double x) {
    char text[64];
    std::snprintf(text, sizeof(text), hex ? "%0.*a " : "%0.*f ", digits, x);
    return std::string(text);
  };
  std::string line = number(t_s) + object + " " + kind + " ";
  for (const double x : {p.x(), p.y(), p.z(), q.w(), q.x(), q.y(), q.z()}) line += number(x);
  return line + (kind == "POSE" ? "\r\n" : "\n");
}

}  // namespace camstick::drivers
