#include "core/io/tum.h"

#include <fmt/format.h>

#include <cmath>
#include <iterator>
#include <sstream>

#include "core/errors.h"
#include "core/geometry/se3.h"
#include "core/io/atomic_file.h"
#include "core/io/text_input.h"

namespace camstick::io {
Trajectory parse_tum(const std::string& text, const std::string& source_name) {
  Trajectory trajectory;
  for (const TextLine& line : split_lines(text)) {
    const auto where = [&] { return fmt::format("{}:{}: ", source_name, line.number); };
    const std::string content = trim(line.text);
    if (content.empty() || content[0] == '#') continue;
    std::istringstream fields(content);
    std::vector<std::string> tokens;
    for (std::string token; fields >> token;) tokens.push_back(token);
    if (tokens.size() != 8) {
      throw InputError(where() + fmt::format("{} fields (expected 8: t tx ty tz qx qy qz qw)", tokens.size()));
    }
    double v[8];
    for (int i = 0; i < 8; ++i) {
      const auto value = parse_number(tokens[i]);
      if (!value) {
        throw InputError(where() + fmt::format("field {} is '{}' (expected a number)", i + 1, tokens[i]));
      }
      if (!std::isfinite(*value)) {
        throw InputError(where() + fmt::format("field {} is '{}' (expected a finite number)", i + 1, tokens[i]));
      }
      v[i] = *value;
    }
    const Eigen::Quaterniond q(v[7], v[4], v[5], v[6]);
    if (std::abs(q.norm() - 1.0) > kTumQuaternionNormTolerance) {
      throw InputError(where() + fmt::format("quaternion norm {:.9g} (expected 1 within {:g})", q.norm(),
                                             kTumQuaternionNormTolerance));
    }
    if (!trajectory.empty() && !(v[0] > trajectory.back().t_s)) {
      throw InputError(where() + fmt::format("timestamp {:.9f} after {:.9f} (expected strictly "
                                             "increasing timestamps)",
                                             v[0], trajectory.back().t_s));
    }
    // from_tq normalises: a quaternion written to 4-6 decimals becomes the nearest rotation.
    trajectory.push_back({v[0], se3::from_tq(Eigen::Vector3d(v[1], v[2], v[3]), q.normalized())});
  }
  return trajectory;
}

Trajectory read_tum(const std::filesystem::path& path) { return parse_tum(read_file(path), path.string()); }

std::string format_tum_header(const std::string& header_comment) {
  std::string out;
  if (!header_comment.empty()) {
    std::istringstream lines(header_comment);
    for (std::string line; std::getline(lines, line);) out += "# " + line + "\n";
  }
  out += "# t tx ty tz qx qy qz qw\n";
  return out;
}

void append_tum_line(std::string& out, const StampedPose& sample) {
  Eigen::Quaterniond q(sample.pose.linear());
  q.normalize();
  // One sign for the quaternion, so that identical rotations give identical files.
  if (q.w() < 0.0) q.coeffs() *= -1.0;
  const Eigen::Vector3d& t = sample.pose.translation();
  fmt::format_to(std::back_inserter(out), "{:.9f} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g}\n",
                 sample.t_s, t.x(), t.y(), t.z(), q.x(), q.y(), q.z(), q.w());
}

std::string format_tum(const Trajectory& trajectory, const std::string& header_comment) {
  std::string out;
  out.reserve(trajectory.size() * 120 + header_comment.size() + 64);
  out += format_tum_header(header_comment);
  for (const StampedPose& sample : trajectory) append_tum_line(out, sample);
  return out;
}

void write_tum(const std::filesystem::path& path, const Trajectory& trajectory, const std::string& header_comment) {
  for (size_t i = 1; i < trajectory.size(); ++i) {
    if (!(trajectory[i].t_s > trajectory[i - 1].t_s)) {
      throw InputError(
          fmt::format("{}: pose {} has timestamp {:.9f} after {:.9f} (expected "
                      "strictly increasing timestamps)",
                      path.string(), i + 1, trajectory[i].t_s, trajectory[i - 1].t_s));
    }
  }
  write_file_atomically(path, format_tum(trajectory, header_comment));
}

}  // namespace camstick::io
