#include "core/io/calibration_file.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <Eigen/Eigenvalues>
#include <algorithm>

#include "core/io/atomic_file.h"
#include "core/io/yaml_map.h"

namespace camstick::io {
namespace {

std::optional<Matrix6d> read_covariance(YamlMap& m, const std::string& key) {
  if (!m.has(key)) return std::nullopt;
  const auto values = m.numbers(key, 36);
  Matrix6d covariance;
  for (int i = 0; i < 36; ++i) covariance(i / 6, i % 6) = values[i];
  if (!covariance.isApprox(covariance.transpose(), 1e-9)) {
    m.fail(key, "not symmetric", "a symmetric 6x6 covariance, row-major");
  }
  // A covariance is positive semi-definite: a negative variance (or eigenvalue, beyond the
  // rounding of 17 printed digits) would make every gate and NEES on it meaningless.
  const Eigen::SelfAdjointEigenSolver<Matrix6d> eigen(0.5 * (covariance + covariance.transpose()));
  const double tolerance = 1e-12 * std::max(1.0, covariance.diagonal().cwiseAbs().maxCoeff());
  for (int i = 0; i < 6; ++i) {
    if (covariance(i, i) < 0.0) {
      m.fail(key, fmt::format("variance {} of axis {} is negative", covariance(i, i), i),
             "a covariance (variances >= 0)");
    }
  }
  if (eigen.eigenvalues().minCoeff() < -tolerance) {
    m.fail(key, fmt::format("not positive semi-definite (smallest eigenvalue {})", eigen.eigenvalues().minCoeff()),
           "a covariance (positive semi-definite)");
  }
  return covariance;
}

void emit_covariance(YAML::Emitter& out, const std::string& key, const std::optional<Matrix6d>& covariance) {
  if (!covariance) return;
  out << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (int i = 0; i < 36; ++i) out << (*covariance)(i / 6, i % 6);
  out << YAML::EndSeq;
}

}  // namespace

CalibrationFile read_calibration(const std::filesystem::path& path) {
  YamlMap m = YamlMap::load_file(path.string());
  CalibrationFile c;
  c.T_H1_C = m.pose("T_H1_C");
  c.T_H2_C = m.pose("T_H2_C");
  if (m.has("T_W_B")) c.T_W_B = m.pose("T_W_B");
  c.covariance_H1_C = read_covariance(m, "covariance_H1_C");
  c.covariance_H2_C = read_covariance(m, "covariance_H2_C");
  if (m.has("samples")) {
    YamlMap samples = m.map("samples");
    c.samples_used = samples.integer("used", 0);
    c.samples_rejected = samples.integer("rejected", 0);
    if (samples.has("reasons")) {
      YamlMap reasons = samples.map("reasons");
      for (const auto& entry : reasons.node()) {
        const std::string reason = entry.first.Scalar();
        c.rejection_reasons[reason] = reasons.integer(reason, 0);
      }
      reasons.finish();
    }
    samples.finish();
  }
  c.method = m.string_or("method", "");
  // `camstick calibrate` appends a human-readable `summary` mapping (residuals, spreads);
  // readers do not interpret it, but it must be a mapping.
  if (m.has("summary")) m.map("summary");
  m.finish();
  return c;
}

std::string format_calibration(const CalibrationFile& c) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << YAML::BeginMap;
  out << YAML::Key << "T_H1_C" << YAML::Value;
  emit_pose(out, c.T_H1_C);
  out << YAML::Key << "T_H2_C" << YAML::Value;
  emit_pose(out, c.T_H2_C);
  if (c.T_W_B) {
    out << YAML::Key << "T_W_B" << YAML::Value;
    emit_pose(out, *c.T_W_B);
  }
  emit_covariance(out, "covariance_H1_C", c.covariance_H1_C);
  emit_covariance(out, "covariance_H2_C", c.covariance_H2_C);
  out << YAML::Key << "samples" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "used" << YAML::Value << c.samples_used;
  out << YAML::Key << "rejected" << YAML::Value << c.samples_rejected;
  out << YAML::Key << "reasons" << YAML::Value << YAML::BeginMap;
  for (const auto& [reason, count] : c.rejection_reasons) out << YAML::Key << reason << YAML::Value << count;
  out << YAML::EndMap << YAML::EndMap;
  if (!c.method.empty()) out << YAML::Key << "method" << YAML::Value << c.method;
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

void write_calibration(const std::filesystem::path& path, const CalibrationFile& calibration) {
  write_file_atomically(path, format_calibration(calibration));
}

}  // namespace camstick::io
