#include "core/handeye/refine_dataset.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cmath>

#include "core/errors.h"
#include "core/geometry/se3.h"
#include "core/handeye/ceres_pose.h"
#include "core/handeye/refine_options.h"
#include "core/io/covariance_csv.h"
#include "core/io/atomic_file.h"
#include "core/io/yaml_map.h"
#include "core/units.h"

namespace camstick::handeye {
namespace {

constexpr double kMm = units::kMmPerM;
constexpr double kDeg = units::kDegPerRad;

/// sqrt of the diagonal: [mm x3, deg x3].
std::vector<double> sigmas(const Matrix6d& covariance) {
  std::vector<double> out;
  for (int i = 0; i < 6; ++i) out.push_back(std::sqrt(std::max(0.0, covariance(i, i))) * (i < 3 ? kMm : kDeg));
  return out;
}

void emit_numbers(YAML::Emitter& out, const std::string& key, const std::vector<double>& values) {
  out << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (double v : values) out << v;
  out << YAML::EndSeq;
}

/// The change from `from` to `to` in the body frame of `from` (m, rad) and its
/// Mahalanobis distance under `covariance`.
struct Change {
  double translation_m = 0.0, rotation_rad = 0.0, sigmas = 0.0;
};
Change change(const Pose& from, const Pose& to, const Matrix6d& covariance) {
  const Vector6d xi = se3::log(from.inverse() * to);
  return {xi.head<3>().norm(), xi.tail<3>().norm(), std::sqrt(xi.dot(covariance.ldlt().solve(xi)))};
}

/// The detector's covariances, one per observation, matched by stamp.
std::vector<Matrix6d> observation_covariances(const Dataset& dataset, const std::filesystem::path& file) {
  const io::StampedCovariances stamped = io::parse_covariance_csv(io::read_file(file), file.string());
  if (stamped.size() != dataset.target_in_camera.size()) {
    throw InputError(fmt::format("{}: {} covariances for the {} poses of vision/target_in_camera.tum (expected one "
                                 "per pose, at the same stamps)",
                                 file.string(), stamped.size(), dataset.target_in_camera.size()));
  }
  std::vector<Matrix6d> out;
  out.reserve(stamped.size());
  for (size_t i = 0; i < stamped.size(); ++i) {
    if (std::abs(stamped[i].first - dataset.target_in_camera[i].t_s) > 1e-6) {
      throw InputError(fmt::format("{}: covariance {} at t_s {:.9f}, pose {} of vision/target_in_camera.tum at "
                                   "{:.9f} (expected the same stamps)",
                                   file.string(), i + 1, stamped[i].first, i + 1, dataset.target_in_camera[i].t_s));
    }
    out.push_back(stamped[i].second);
  }
  return out;
}

std::string summary_yaml(const DatasetRefinement& d) {
  const RecordingRefinement& r = d.result;
  YAML::Emitter out;
  out.SetDoublePrecision(9);
  out << YAML::BeginMap << YAML::Key << "summary" << YAML::Value << YAML::BeginMap;
  const Pose prior[2] = {d.prior.T_H1_C, d.prior.T_H2_C};
  const Pose refined[2] = {r.T_H1_C, r.T_H2_C};
  const Matrix6d prior_cov[2] = {d.prior.covariance_H1_C, d.prior.covariance_H2_C};
  const Matrix6d refined_cov[2] = {r.covariance_H1_C(), r.covariance_H2_C()};
  for (int k = 0; k < 2; ++k) {
    const Change c = change(prior[k], refined[k], prior_cov[k]);
    out << YAML::Key << fmt::format("controller_{}", k + 1) << YAML::Value << YAML::BeginMap;
    emit_numbers(out, "prior_sigma_mm_deg", sigmas(prior_cov[k]));
    emit_numbers(out, "refined_sigma_mm_deg", sigmas(refined_cov[k]));
    out << YAML::Key << "moved_mm" << YAML::Value << c.translation_m * kMm;
    out << YAML::Key << "moved_deg" << YAML::Value << c.rotation_rad * kDeg;
    out << YAML::Key << "moved_prior_sigmas" << YAML::Value << c.sigmas;
    out << YAML::Key << "used" << YAML::Value << r.controller_used[k];
    out << YAML::Key << "rms_error_mm" << YAML::Value << r.controller_rms_translation_m[k] * kMm;
    out << YAML::Key << "rms_error_deg" << YAML::Value << r.controller_rms_rotation_rad[k] * kDeg;
    out << YAML::EndMap;
  }
  emit_numbers(out, "T_W_B_sigma_mm_deg", sigmas(r.covariance_W_B()));
  out << YAML::Key << "camera_time_offset" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "estimated" << YAML::Value << r.time_offset_estimated;
  out << YAML::Key << "start_ms" << YAML::Value << d.prior.time_offset_s * units::kMsPerS;
  out << YAML::Key << "offset_ms" << YAML::Value << r.time_offset_s * units::kMsPerS;
  out << YAML::Key << "sigma_ms" << YAML::Value << std::sqrt(r.time_offset_variance_s2()) * units::kMsPerS;
  out << YAML::EndMap;
  out << YAML::Key << "fit" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "images" << YAML::Value << r.images;
  out << YAML::Key << "exposures" << YAML::Value << r.exposures;
  out << YAML::Key << "target_observations" << YAML::Value << d.target_observations;
  out << YAML::Key << "target_used" << YAML::Value << r.target_used;
  out << YAML::Key << "target_covariances" << YAML::Value
      << (d.observation_covariances ? "vision/target_in_camera_covariance.csv" : "stated vision sigmas");
  out << YAML::Key << "target_rms_mm" << YAML::Value << r.target_rms_translation_m * kMm;
  out << YAML::Key << "target_rms_deg" << YAML::Value << r.target_rms_rotation_rad * kDeg;
  out << YAML::Key << "gyro_intervals" << YAML::Value << r.gyro_intervals;
  out << YAML::Key << "imu_samples_used" << YAML::Value << r.imu_samples_used;
  out << YAML::Key << "chi2" << YAML::Value << r.chi2;
  out << YAML::Key << "dof" << YAML::Value << r.dof;
  out << YAML::Key << "chi2_per_dof" << YAML::Value << (r.dof > 0 ? r.chi2 / static_cast<double>(r.dof) : 0.0);
  out << YAML::Key << "iterations" << YAML::Value << r.iterations;
  out << YAML::Key << "converged" << YAML::Value << r.converged;
  out << YAML::EndMap;
  if (!r.mean_gyro_bias_rad_s.empty()) {
    out << YAML::Key << "mean_gyro_bias_deg_s" << YAML::Value << YAML::BeginMap;
    for (const auto& [device, b] : r.mean_gyro_bias_rad_s) {
      emit_numbers(out, fmt::format("imu_{}", device), {b.x() * kDeg, b.y() * kDeg, b.z() * kDeg});
    }
    out << YAML::EndMap;
  }
  out << YAML::EndMap << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace

RecordingRefinementOptions dataset_refinement_options(const Dataset& dataset, const fusion::FusionOptions& fusion,
                                                      const std::string& fusion_name) {
  RecordingRefinementOptions o;
  const auto& scenario = dataset.metadata.scenario;
  if (scenario) o = read_refine_options(scenario->section("calibration"), scenario->source);
  apply_fusion_noise(fusion, fusion_name, o);
  return o;
}

RefinementPrior refinement_prior(const CalibrationFile& c, const std::string& name,
                                 std::optional<double> prior_translation_sigma_m,
                                 std::optional<double> prior_rotation_sigma_deg) {
  RefinementPrior p;
  p.T_H1_C = c.T_H1_C;
  p.T_H2_C = c.T_H2_C;
  const bool sigmas_given = prior_translation_sigma_m && prior_rotation_sigma_deg;
  if (prior_translation_sigma_m.has_value() != prior_rotation_sigma_deg.has_value()) {
    throw InputError("refine: a prior sigma needs both a translation and a rotation sigma (expected --prior-sigma-mm "
                     "and --prior-sigma-deg together)");
  }
  const std::optional<Matrix6d>* covariances[2] = {&c.covariance_H1_C, &c.covariance_H2_C};
  Matrix6d* targets[2] = {&p.covariance_H1_C, &p.covariance_H2_C};
  for (int k = 0; k < 2; ++k) {
    if (sigmas_given) {
      *targets[k] = per_axis_covariance(*prior_translation_sigma_m, *prior_rotation_sigma_deg * units::kRadPerDeg);
    } else if (*covariances[k]) {
      *targets[k] = **covariances[k];
    } else {
      throw InputError(fmt::format(
          "{}: no covariance_H{}_C (expected the calibration's covariances, which refine takes as its prior, or "
          "explicit prior sigmas: --prior-sigma-mm and --prior-sigma-deg)",
          name, k + 1));
    }
  }
  if (c.camera_time_offset_s) p.time_offset_s = *c.camera_time_offset_s;
  return p;
}

DatasetRefinement refine_dataset(const Dataset& dataset, const RefinementPrior& prior,
                                 const RecordingRefinementOptions& options) {
  if (dataset.target_in_camera.empty()) {
    throw InputError(fmt::format(
        "{}: the target is seen in none of its {} images (vision/target_in_camera.tum is absent or empty): nothing "
        "to refine from (expected a recording in which the target is detected, camstick detect)",
        dataset.directory.string(), dataset.images.size()));
  }
  DatasetRefinement out;
  out.prior = prior;
  out.target_observations = static_cast<long>(dataset.target_in_camera.size());
  std::vector<Matrix6d> covariances;
  const std::filesystem::path covariance_file = dataset.directory / "vision/target_in_camera_covariance.csv";
  if (std::filesystem::exists(covariance_file)) {
    covariances = observation_covariances(dataset, covariance_file);
    out.observation_covariances = true;
  }
  RecordingObservations in;
  in.controller_1 = &dataset.controller_1;
  in.controller_2 = &dataset.controller_2;
  in.target_in_camera = &dataset.target_in_camera;
  if (out.observation_covariances) in.target_covariances = &covariances;
  for (const ImageStamp& image : dataset.images) in.image_stamps_s.push_back(image.t_s);
  for (const auto& [device, samples] : dataset.imu) in.imu[device] = &samples;
  out.result = refine_from_recording(in, prior, options);
  return out;
}

CalibrationFile to_calibration_file(const DatasetRefinement& d, const std::string& method) {
  const RecordingRefinement& r = d.result;
  CalibrationFile file;
  file.T_H1_C = r.T_H1_C;
  file.T_H2_C = r.T_H2_C;
  file.T_W_B = r.T_W_B;
  file.covariance_H1_C = r.covariance_H1_C();
  file.covariance_H2_C = r.covariance_H2_C();
  file.covariance_W_B = r.covariance_W_B();
  file.camera_time_offset_s = r.time_offset_s;
  file.camera_time_offset_variance_s2 = r.time_offset_variance_s2();
  file.samples_used = r.target_used;
  file.rejection_reasons = r.rejected;
  for (const auto& [reason, count] : r.rejected) file.samples_rejected += count;
  file.method = method;
  return file;
}

std::string format_refined_file(const DatasetRefinement& d, const std::string& method) {
  return io::format_calibration(to_calibration_file(d, method)) + summary_yaml(d);
}

std::string refinement_summary_text(const DatasetRefinement& d) {
  const RecordingRefinement& r = d.result;
  std::string text = fmt::format(
      "refine: {} exposures ({} images), {} of {} target observations used{}; controllers used at {} and {} "
      "exposures; {} gyro intervals ({} IMU samples)\n",
      r.exposures, r.images, r.target_used, d.target_observations,
      d.observation_covariances ? " (with the detector's covariances)" : "", r.controller_used[0],
      r.controller_used[1], r.gyro_intervals, r.imu_samples_used);
  long rejected = 0;
  std::string reasons;
  for (const auto& [reason, count] : r.rejected) {
    rejected += count;
    reasons += fmt::format(", {} {}", reason, count);
  }
  text += fmt::format("left out: {}{}\n", rejected, reasons);
  const Pose prior[2] = {d.prior.T_H1_C, d.prior.T_H2_C};
  const Pose refined[2] = {r.T_H1_C, r.T_H2_C};
  const Matrix6d prior_cov[2] = {d.prior.covariance_H1_C, d.prior.covariance_H2_C};
  const Matrix6d refined_cov[2] = {r.covariance_H1_C(), r.covariance_H2_C()};
  for (int k = 0; k < 2; ++k) {
    const Change c = change(prior[k], refined[k], prior_cov[k]);
    const auto before = sigmas(prior_cov[k]);
    const auto after = sigmas(refined_cov[k]);
    text += fmt::format(
        "X_{}: moved {:.3f} mm, {:.4f} deg ({:.2f} prior sigmas); 1-sigma [{:.3f}, {:.3f}, {:.3f}] mm, [{:.4f}, "
        "{:.4f}, {:.4f}] deg (prior [{:.3f}, {:.3f}, {:.3f}] mm, [{:.4f}, {:.4f}, {:.4f}] deg)\n",
        k + 1, c.translation_m * kMm, c.rotation_rad * kDeg, c.sigmas, after[0], after[1], after[2], after[3],
        after[4], after[5], before[0], before[1], before[2], before[3], before[4], before[5]);
  }
  const auto s_wb = sigmas(r.covariance_W_B());
  text += fmt::format("T_W_B: t = [{:.2f}, {:.2f}, {:.2f}] mm, 1-sigma [{:.3f}, {:.3f}, {:.3f}] mm, [{:.4f}, {:.4f}, "
                      "{:.4f}] deg\n",
                      r.T_W_B.translation().x() * kMm, r.T_W_B.translation().y() * kMm,
                      r.T_W_B.translation().z() * kMm, s_wb[0], s_wb[1], s_wb[2], s_wb[3], s_wb[4], s_wb[5]);
  if (r.time_offset_estimated) {
    text += fmt::format("camera time offset: {:.3f} ms +- {:.3f} ms (from {:.3f} ms)\n",
                        r.time_offset_s * units::kMsPerS, std::sqrt(r.time_offset_variance_s2()) * units::kMsPerS,
                        d.prior.time_offset_s * units::kMsPerS);
  } else {
    text += fmt::format("camera time offset: kept at {:.3f} ms\n", r.time_offset_s * units::kMsPerS);
  }
  text += fmt::format("fit: chi2 {:.1f} over {} dof ({:.3f} per dof), {} iterations{}; target residual rms {:.3f} mm, "
                      "{:.4f} deg\n",
                      r.chi2, r.dof, r.dof > 0 ? r.chi2 / static_cast<double>(r.dof) : 0.0, r.iterations,
                      r.converged ? "" : " (NOT converged)", r.target_rms_translation_m * kMm,
                      r.target_rms_rotation_rad * kDeg);
  return text;
}

}  // namespace camstick::handeye
