#include "core/io/tum.h"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <sstream>

#include "core/errors.h"
#include "core/geometry/se3.h"
#include "core/io/atomic_file.h"

namespace camstick::io {
namespace {

// Quaternions written with 9+ digits are unit to ~1e-9; anything farther than this is
// not a rotation someone meant to write.
constexpr double kUnitQuaternionTolerance = 1e-6;

bool parse_double(std::string_view token, double& value) {
  const char* end = token.data() + token.size();
  auto [ptr, ec] = std::from_chars(token.data(), end, value);
  return ec == std::errc() && ptr == end;
}

}  // namespace

Trajectory parse_tum(const std::string& text, const std::string& source_name) {
  Trajectory trajectory;
  std::istringstream lines(text);
  std::string line;
  int line_number = 0;
  while (std::getline(lines, line)) {
    ++line_number;
    const auto where = [&] { return fmt::format("{}:{}: ", source_name, line_number); };
    const size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream fields(line);
    std::vector<std::string> tokens;
    for (std::string token; fields >> token;) tokens.push_back(token);
    if (tokens.size() != 8) {
      throw InputError(where() + fmt::format("{} fields (expected 8: t tx ty tz qx qy qz qw)",
                                             tokens.size()));
    }
    double v[8];
    for (int i = 0; i < 8; ++i) {
      if (!parse_double(tokens[i], v[i])) {
        throw InputError(where() + fmt::format("field {} is '{}' (expected a number)", i + 1,
                                               tokens[i]));
      }
      if (!std::isfinite(v[i])) {
        throw InputError(where() + fmt::format("field {} is '{}' (expected a finite number)",
                                               i + 1, tokens[i]));
      }
    }
    const Eigen::Quaterniond q(v[7], v[4], v[5], v[6]);
    if (std::abs(q.norm() - 1.0) > kUnitQuaternionTolerance) {
      throw InputError(where() + fmt::format("quaternion norm {:.9g} (expected 1 within {:g})",
                                             q.norm(), kUnitQuaternionTolerance));
    }
    if (!trajectory.empty() && !(v[0] > trajectory.back().t_s)) {
      throw InputError(where() + fmt::format("timestamp {:.9f} after {:.9f} (expected strictly "
                                             "increasing timestamps)",
                                             v[0], trajectory.back().t_s));
    }
    trajectory.push_back({v[0], se3::from_tq(Eigen::Vector3d(v[1], v[2], v[3]), q)});
  }
  return trajectory;
}

Trajectory read_tum(const std::filesystem::path& path) {
  return parse_tum(read_file(path), path.string());
}

std::string format_tum(const Trajectory& trajectory, const std::string& header_comment) {
  std::string out;
  out.reserve(trajectory.size() * 120 + header_comment.size() + 64);
  if (!header_comment.empty()) {
    std::istringstream lines(header_comment);
    for (std::string line; std::getline(lines, line);) out += "# " + line + "\n";
  }
  out += "# t tx ty tz qx qy qz qw\n";
  for (const StampedPose& sample : trajectory) {
    Eigen::Quaterniond q(sample.pose.linear());
    q.normalize();
    // One sign for the quaternion, so that identical rotations give identical files.
    if (q.w() < 0.0) q.coeffs() *= -1.0;
    const Eigen::Vector3d& t = sample.pose.translation();
    fmt::format_to(std::back_inserter(out), "{:.9f} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g}\n",
                   sample.t_s, t.x(), t.y(), t.z(), q.x(), q.y(), q.z(), q.w());
  }
  return out;
}

void write_tum(const std::filesystem::path& path, const Trajectory& trajectory,
               const std::string& header_comment) {
  for (size_t i = 1; i < trajectory.size(); ++i) {
    if (!(trajectory[i].t_s > trajectory[i - 1].t_s)) {
      throw InputError(fmt::format("{}: pose {} has timestamp {:.9f} after {:.9f} (expected "
                                   "strictly increasing timestamps)",
                                   path.string(), i + 1, trajectory[i].t_s, trajectory[i - 1].t_s));
    }
  }
  write_file_atomically(path, format_tum(trajectory, header_comment));
}

}  // namespace camstick::io
