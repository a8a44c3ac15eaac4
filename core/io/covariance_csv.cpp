#include "core/io/covariance_csv.h"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <iterator>

#include "core/errors.h"
#include "core/io/text_input.h"

namespace camstick::io {
namespace {

constexpr int kFields = 37;

std::string header() {
  std::string out = "t_s";
  for (int r = 0; r < 6; ++r) {
    for (int c = 0; c < 6; ++c) out += fmt::format(",c{}{}", r, c);
  }
  return out;
}

/// The first rule `C` breaks as a covariance, or empty.
std::string covariance_problem(const Matrix6d& C) {
  const double scale = std::max(1e-300, C.diagonal().cwiseAbs().maxCoeff());
  // 10 printed digits: a symmetric matrix reads back symmetric to about 1e-9 relative.
  if ((C - C.transpose()).cwiseAbs().maxCoeff() > 1e-8 * scale) return "not symmetric";
  for (int i = 0; i < 6; ++i) {
    if (C(i, i) < 0.0) return fmt::format("variance {} of axis {} is negative", C(i, i), i);
  }
  const Eigen::SelfAdjointEigenSolver<Matrix6d> eigen(0.5 * (C + C.transpose()));
  if (eigen.eigenvalues().minCoeff() < -1e-8 * scale) {
    return fmt::format("not positive semi-definite (smallest eigenvalue {})", eigen.eigenvalues().minCoeff());
  }
  return "";
}

}  // namespace

std::string format_covariance_csv(const StampedCovariances& covariances) {
  std::string out = header() + "\n";
  for (const auto& [t, C] : covariances) {
    fmt::format_to(std::back_inserter(out), "{:.9f}", t);
    for (int r = 0; r < 6; ++r) {
      for (int c = 0; c < 6; ++c) fmt::format_to(std::back_inserter(out), ",{:.9e}", C(r, c));
    }
    out += "\n";
  }
  return out;
}

StampedCovariances parse_covariance_csv(const std::string& text, const std::string& source_name) {
  const std::string expected_header = header();
  StampedCovariances out;
  bool header_seen = false;
  for (const TextLine& l : split_lines(text)) {
    const std::string line = trim(l.text);
    if (line.empty()) continue;
    if (!header_seen) {
      if (line != expected_header) {
        throw InputError(fmt::format("{}:{}: header '{}' (expected 't_s,c00,c01,...,c55', 37 columns)", source_name,
                                     l.number, line.substr(0, 80)));
      }
      header_seen = true;
      continue;
    }
    double v[kFields];
    parse_finite_fields(line, v, kFields, source_name, l.number);
    if (!out.empty() && !(v[0] > out.back().first)) {
      throw InputError(fmt::format("{}:{}: t_s {:.9f} after {:.9f} (expected strictly increasing)", source_name,
                                   l.number, v[0], out.back().first));
    }
    Matrix6d C;
    for (int i = 0; i < 36; ++i) C(i / 6, i % 6) = v[i + 1];
    const std::string problem = covariance_problem(C);
    if (!problem.empty()) {
      throw InputError(fmt::format("{}:{}: the covariance is {} (expected a symmetric positive semi-definite 6x6)",
                                   source_name, l.number, problem));
    }
    out.emplace_back(v[0], 0.5 * (C + C.transpose()));
  }
  if (!header_seen) throw InputError(fmt::format("{}:1: no header (expected 't_s,c00,c01,...,c55')", source_name));
  return out;
}

}  // namespace camstick::io
