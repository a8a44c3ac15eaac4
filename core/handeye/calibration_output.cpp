#include "core/handeye/calibration_output.h"
#include "core/units.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <set>

#include "core/io/atomic_file.h"
#include "core/io/counts_text.h"
#include "core/io/yaml_map.h"

namespace camstick::handeye {
namespace {

constexpr double kRadToDeg = units::kDegPerRad;

std::string method_text(const HandEyeCalibration& c) {
  std::string text = fmt::format("{}, {} sets of {} ({}), Ceres combination", c.options.solver, c.options.set_count,
                                 c.options.set_size,
                                 c.overlapping_sets ? fmt::format("overlapping random sets: only {} samples", c.samples)
                                                    : to_string(c.options.set_selection));
  if (c.joint) {
    text += fmt::format(", joint refinement of X_1, X_2, T_W_B ({} loss, scale {})", c.options.joint.robust_loss,
                        c.options.joint.robust_scale);
  }
  return text;
}

/// Distinct samples in the sets (overlapping random sets share samples).
long samples_in_sets(const HandEyeCalibration& c) {
  std::set<int> used;
  for (const auto& set : c.sets) used.insert(set.begin(), set.end());
  return static_cast<long>(used.size());
}

/// sqrt of the diagonal: [mm x3, deg x3].
std::vector<double> sigmas(const Matrix6d& covariance) {
  std::vector<double> out;
  for (int i = 0; i < 6; ++i) out.push_back(std::sqrt(std::max(0.0, covariance(i, i))) * (i < 3 ? 1e3 : kRadToDeg));
  return out;
}

Eigen::Vector3d rpy_deg(const Eigen::Matrix3d& R) {
  // R = Rz(yaw) Ry(pitch) Rx(roll), as the scenario files write rotations.
  return Eigen::Vector3d(std::atan2(R(2, 1), R(2, 2)), std::asin(std::clamp(-R(2, 0), -1.0, 1.0)),
                         std::atan2(R(1, 0), R(0, 0))) *
         kRadToDeg;
}

std::string pose_text(const Pose& T) {
  const Eigen::Vector3d t = T.translation() * 1e3;
  const Eigen::Vector3d rpy = rpy_deg(T.linear());
  return fmt::format("t = [{:.2f}, {:.2f}, {:.2f}] mm, rpy = [{:.3f}, {:.3f}, {:.3f}] deg", t.x(), t.y(), t.z(),
                     rpy.x(), rpy.y(), rpy.z());
}

void emit_numbers(YAML::Emitter& out, const std::string& key, const std::vector<double>& values) {
  out << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (double v : values) out << v;
  out << YAML::EndSeq;
}

std::string summary_yaml(const HandEyeCalibration& c, const std::optional<CameraAgreement>& agreement) {
  YAML::Emitter out;
  out.SetDoublePrecision(9);
  out << YAML::BeginMap << YAML::Key << "summary" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "solver" << YAML::Value << c.options.solver;
  out << YAML::Key << "sets" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "count" << YAML::Value
      << c.sets.size() << YAML::Key << "size" << YAML::Value << c.options.set_size << YAML::Key << "selection"
      << YAML::Value << (c.overlapping_sets ? "overlapping_random" : to_string(c.options.set_selection))
      << YAML::EndMap;
  for (int k = 0; k < 2; ++k) {
    const ControllerCalibration& cc = c.controllers[static_cast<size_t>(k)];
    out << YAML::Key << fmt::format("controller_{}", k + 1) << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "pairs_used" << YAML::Value << cc.pairs_used;
    out << YAML::Key << "pairs_small_rotation" << YAML::Value << cc.pairs_small_rotation;
    out << YAML::Key << "singles_spread_mm" << YAML::Value << cc.combined.translation_spread_m * 1e3;
    out << YAML::Key << "singles_spread_deg" << YAML::Value << cc.combined.rotation_spread_rad * kRadToDeg;
    out << YAML::Key << "combined" << YAML::Value;
    io::emit_pose(out, cc.combined.T);
    if (cc.combined.covariance) emit_numbers(out, "combined_sigma_mm_deg", sigmas(*cc.combined.covariance));
    if (c.joint) {
      const Matrix6d cov = k == 0 ? c.joint->covariance_H1_C() : c.joint->covariance_H2_C();
      emit_numbers(out, "joint_sigma_mm_deg", sigmas(cov));
      out << YAML::Key << "joint_rms_residual_mm" << YAML::Value << c.joint->rms_translation_m[k] * 1e3;
      out << YAML::Key << "joint_rms_residual_deg" << YAML::Value << c.joint->rms_rotation_rad[k] * kRadToDeg;
    }
    out << YAML::EndMap;
  }
  if (c.joint) {
    out << YAML::Key << "joint_refinement" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "samples" << YAML::Value << c.joint->samples;
    out << YAML::Key << "outliers" << YAML::Value << c.joint->outliers;
    out << YAML::Key << "chi2_per_dof" << YAML::Value << c.joint->chi2_per_dof;
    out << YAML::Key << "iterations" << YAML::Value << c.joint->iterations;
    out << YAML::Key << "converged" << YAML::Value << c.joint->converged;
    emit_numbers(out, "T_W_B_sigma_mm_deg", sigmas(c.joint->covariance_W_B()));
    out << YAML::EndMap;
  }
  if (agreement) {
    out << YAML::Key << "camera_agreement" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "stamps" << YAML::Value << agreement->translation.count;
    out << YAML::Key << "unmatched" << YAML::Value << agreement->unmatched;
    out << YAML::Key << "mean_mm" << YAML::Value << agreement->translation.mean * 1e3;
    out << YAML::Key << "max_mm" << YAML::Value << agreement->translation.max * 1e3;
    out << YAML::Key << "std_mm" << YAML::Value << agreement->translation.std * 1e3;
    out << YAML::Key << "mean_deg" << YAML::Value << agreement->rotation.mean * kRadToDeg;
    out << YAML::Key << "max_deg" << YAML::Value << agreement->rotation.max * kRadToDeg;
    out << YAML::Key << "std_deg" << YAML::Value << agreement->rotation.std * kRadToDeg;
    out << YAML::EndMap;
  }
  out << YAML::EndMap << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace

CalibrationFile to_calibration_file(const HandEyeCalibration& c, const SampleSet& samples) {
  CalibrationFile file;
  file.T_H1_C = c.X(1);
  file.T_H2_C = c.X(2);
  file.method = method_text(c);
  file.rejection_reasons = samples.rejected;
  if (c.joint) {
    file.T_W_B = c.joint->T_W_B;
    file.covariance_H1_C = c.joint->covariance_H1_C();
    file.covariance_H2_C = c.joint->covariance_H2_C();
    file.samples_used = c.joint->samples;
  } else {
    file.covariance_H1_C = c.controllers[0].combined.covariance;
    file.covariance_H2_C = c.controllers[1].combined.covariance;
    file.samples_used = samples_in_sets(c);
    const long unused = c.samples - file.samples_used;
    if (unused > 0) file.rejection_reasons["not_in_any_set"] = unused;
  }
  file.samples_rejected = 0;
  for (const auto& [reason, count] : file.rejection_reasons) file.samples_rejected += count;
  return file;
}

std::string format_handeye_file(const HandEyeCalibration& c, const SampleSet& samples,
                                const std::optional<CameraAgreement>& agreement) {
  return io::format_calibration(to_calibration_file(c, samples)) + summary_yaml(c, agreement);
}

void write_handeye_file(const std::filesystem::path& path, const std::string& first_line, const HandEyeCalibration& c,
                        const SampleSet& samples, const std::optional<CameraAgreement>& agreement) {
  io::write_file_atomically(path, first_line + "\n" + format_handeye_file(c, samples, agreement));
}

std::string summary_text(const HandEyeCalibration& c, const SampleSet& samples,
                         const std::optional<CameraAgreement>& agreement) {
  const CalibrationFile file = to_calibration_file(c, samples);
  std::string text = fmt::format("method: {}\n", file.method);
  text += fmt::format("samples: {} used, {} rejected ({})\n", file.samples_used, file.samples_rejected,
                      io::counts_text(file.rejection_reasons));
  for (int k = 0; k < 2; ++k) {
    const ControllerCalibration& cc = c.controllers[static_cast<size_t>(k)];
    text += fmt::format(
        "controller {}: {} pairs used, {} dropped (rotation < {} deg); singles spread {:.3f} mm, "
        "{:.4f} deg\n",
        k + 1, cc.pairs_used, cc.pairs_small_rotation, c.options.motion.min_pair_rotation_deg,
        cc.combined.translation_spread_m * 1e3, cc.combined.rotation_spread_rad * kRadToDeg);
    text += fmt::format("  combined X_{}: {}\n", k + 1, pose_text(cc.combined.T));
    if (c.joint) {
      const auto s = sigmas(k == 0 ? c.joint->covariance_H1_C() : c.joint->covariance_H2_C());
      text += fmt::format("  joint    X_{}: {}\n", k + 1, pose_text(k == 0 ? c.joint->T_H1_C : c.joint->T_H2_C));
      text += fmt::format(
          "  joint 1-sigma: [{:.3f}, {:.3f}, {:.3f}] mm, [{:.4f}, {:.4f}, {:.4f}] deg; rms residual "
          "{:.3f} mm, {:.4f} deg\n",
          s[0], s[1], s[2], s[3], s[4], s[5], c.joint->rms_translation_m[k] * 1e3,
          c.joint->rms_rotation_rad[k] * kRadToDeg);
    }
  }
  if (c.joint) {
    text += fmt::format("joint refinement: {} samples, {} outliers, chi2/dof {:.3f}, {} iterations{}\n",
                        c.joint->samples, c.joint->outliers, c.joint->chi2_per_dof, c.joint->iterations,
                        c.joint->converged ? "" : " (NOT converged)");
    text += fmt::format("  T_W_B: {}\n", pose_text(c.joint->T_W_B));
  }
  if (agreement) {
    text += fmt::format(
        "camera poses through controller 1 vs 2 (T_C1_C2 over {} tracking stamps, {} unmatched): "
        "mean {:.3f} mm / {:.4f} deg, max {:.3f} mm / {:.4f} deg, std {:.3f} mm / {:.4f} deg\n",
        agreement->translation.count, agreement->unmatched, agreement->translation.mean * 1e3,
        agreement->rotation.mean * kRadToDeg, agreement->translation.max * 1e3, agreement->rotation.max * kRadToDeg,
        agreement->translation.std * 1e3, agreement->rotation.std * kRadToDeg);
  }
  return text;
}

}  // namespace camstick::handeye
