#include "core/io/optical_fix_csv.h"

#include <fmt/format.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <iterator>
#include <stdexcept>

#include "core/errors.h"
#include "core/geometry/se3.h"
#include "core/io/text_input.h"
#include "core/io/tum.h"

namespace camstick::io {
namespace {

constexpr int kPoseFields = 8;             // t_s, position, quaternion
constexpr int kFields = kPoseFields + 21;  // and the covariance's upper triangle

std::string header() {
  std::string h = "t_s,x_m,y_m,z_m,qx,qy,qz,qw";
  for (int i = 0; i < 6; ++i) {
    for (int j = i; j < 6; ++j) h += fmt::format(",c{}{}", i, j);
  }
  return h;
}

}  // namespace

std::string format_optical_fix_csv(const std::vector<PoseSample>& fixes, const std::string& origin) {
  std::string out = "# " + origin + "\n" + header() + "\n";
  out.reserve(out.size() + fixes.size() * 520);
  for (const PoseSample& s : fixes) {
    if (!s.covariance) throw std::invalid_argument("format_optical_fix_csv: a fix without its covariance");
    Eigen::Quaterniond q(s.T_W_H.linear());
    q.normalize();
    if (q.w() < 0.0) q.coeffs() *= -1.0;  // one sign, as in the TUM files
    const Eigen::Vector3d& t = s.T_W_H.translation();
    fmt::format_to(std::back_inserter(out), "{:.9f},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}", s.t_s,
                   t.x(), t.y(), t.z(), q.x(), q.y(), q.z(), q.w());
    for (int i = 0; i < 6; ++i) {
      for (int j = i; j < 6; ++j) fmt::format_to(std::back_inserter(out), ",{:.17g}", (*s.covariance)(i, j));
    }
    out += '\n';
  }
  return out;
}

std::vector<PoseSample> parse_optical_fix_csv(const std::string& text, int device, const std::string& source_name) {
  const std::string expected_header = header();
  std::vector<PoseSample> fixes;
  bool header_seen = false;
  for (const TextLine& l : split_lines(text)) {
    const std::string line = trim(l.text);
    if (line.empty() || (line[0] == '#' && !header_seen)) continue;
    const auto where = [&] { return fmt::format("{}:{}: ", source_name, l.number); };
    if (!header_seen) {
      if (line != expected_header) {
        throw InputError(where() + fmt::format("header '{}' (expected '{}')", line, expected_header));
      }
      header_seen = true;
      continue;
    }
    double v[kFields];
    parse_finite_fields(line, v, kFields, source_name, l.number);
    const Eigen::Quaterniond q(v[7], v[4], v[5], v[6]);
    if (std::abs(q.norm() - 1.0) > kTumQuaternionNormTolerance) {
      throw InputError(where() + fmt::format("quaternion norm {:.9g} (expected 1 within {:g})", q.norm(),
                                             kTumQuaternionNormTolerance));
    }
    Matrix6d covariance;
    for (int i = 0, k = kPoseFields; i < 6; ++i) {
      for (int j = i; j < 6; ++j, ++k) covariance(i, j) = covariance(j, i) = v[k];
    }
    if (Eigen::LLT<Matrix6d>(covariance).info() != Eigen::Success) {
      throw InputError(where() + "covariance c00..c55 (expected a symmetric positive-definite 6x6 matrix)");
    }
    if (!fixes.empty() && !(v[0] > fixes.back().t_s)) {
      throw InputError(where() +
                       fmt::format("t_s {:.9f} after {:.9f} (expected strictly increasing)", v[0], fixes.back().t_s));
    }
    fixes.push_back({v[0], device, se3::from_tq(Eigen::Vector3d(v[1], v[2], v[3]), q.normalized()), covariance, true});
  }
  if (!header_seen) throw InputError(fmt::format("{}:1: no header (expected '{}')", source_name, expected_header));
  return fixes;
}

}  // namespace camstick::io
