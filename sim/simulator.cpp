#include "sim/simulator.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cmath>

#include "core/errors.h"
#include "core/fusion/fusion_yaml.h"
#include "core/geometry/se3.h"
#include "core/handeye/options.h"
#include "core/io/atomic_file.h"
#include "core/io/dataset_io.h"
#include "core/io/yaml_map.h"
#include "core/system/interrupt.h"
#include "core/system/progress.h"
#include "core/version.h"
#include "core/vision/target_yaml.h"
#include "sim/imu/imu_config.h"
#include "sim/noise.h"
#include "sim/random_streams.h"

namespace camstick::sim {
namespace {

/// "Oracle vision": T_C_B is the truth with a Gaussian body-frame perturbation, for
/// images in which the target is in view. The rendered pipeline replaces it by setting
/// the vision profile to `rendered` (then T_C_B comes from `camstick detect`).
struct OracleVision {
  GaussianPoseNoise noise;
  double min_range_m = 0.2, max_range_m = 2.0;
  double visible_extent_m = 0.15;  ///< points at this distance along B's axes must project

  explicit OracleVision(const Section& section) {
    io::YamlMap m(section.params, section.file, section.prefix);
    m.string("profile");
    if (section.kind == "oracle") {
      noise = read_gaussian_pose_noise(m);
      min_range_m = m.number_or("min_range_m", 0.2, 0.0, 100.0);
      max_range_m = m.number_or("max_range_m", 2.0, 0.0, 100.0);
      visible_extent_m = m.number_or("visible_extent_m", 0.15, 0.0, 10.0);
    }
    m.finish();
  }

  /// The target is seen when the camera is inside the corner's open octant, within
  /// range, and the corner and the far ends of its three edges project into the image.
  bool in_view(const FisheyeCamera& camera, const Pose& T_C_B) const {
    const Eigen::Vector3d p_B_C = T_C_B.inverse().translation();
    if (!(p_B_C.minCoeff() > 0.0)) return false;
    const double range = T_C_B.translation().norm();
    if (range < min_range_m || range > max_range_m) return false;
    for (int axis = -1; axis < 3; ++axis) {
      Eigen::Vector3d p_B = Eigen::Vector3d::Zero();
      if (axis >= 0) p_B[axis] = visible_extent_m;
      if (!camera.project(T_C_B * p_B)) return false;
    }
    return true;
  }
};

}  // namespace

namespace {

void check_dataset_index(const Scenario& scenario, int index) {
  if (index < 1 || index > scenario.dataset_count) {
    throw InputError(
        fmt::format("{}: dataset {} does not exist (expected 1..{})", scenario.file, index, scenario.dataset_count));
  }
}

}  // namespace

std::vector<ImageTime> image_times(const Scenario& scenario, int index, long* not_increasing) {
  check_dataset_index(scenario, index);
  const std::uint64_t seed = dataset_seed(scenario.seed, index);
  const double duration_s = scenario.durations_s[static_cast<size_t>(index - 1)];
  std::mt19937_64 jitter = make_stream(seed, "camera.jitter", 0);
  const double interval = 1.0 / scenario.rates.camera_hz;
  std::vector<ImageTime> out;
  // The first exposure half an interval in, so that every image has tracking around it.
  for (long i = 0;; ++i) {
    const double t_true =
        (static_cast<double>(i) + 0.5) * interval + scenario.rates.camera_jitter_s * standard_normal(jitter);
    if (t_true > duration_s - 0.5 * interval) break;
    const double t_stamp = t_true + scenario.rates.camera_time_offset_s;
    if (!out.empty() && !(t_stamp > out.back().stamp_s)) {
      if (not_increasing) ++*not_increasing;
      continue;
    }
    out.push_back({t_true, t_stamp, i});
  }
  return out;
}

void simulate_images(const Scenario& scenario, int index, const Motion& motion, SimulatedDataset& out) {
  const OracleVision vision(scenario.vision);
  const std::uint64_t seed = dataset_seed(scenario.seed, index);
  std::mt19937_64 vision_translation = make_stream(seed, "vision.translation", 0);
  std::mt19937_64 vision_rotation = make_stream(seed, "vision.rotation", 0);
  long not_increasing = 0;
  const std::vector<ImageTime> images = image_times(scenario, index, &not_increasing);
  if (not_increasing > 0) out.not_delivered["image_stamp_not_increasing"] = not_increasing;
  for (const ImageTime& image : images) {
    const double t_true = image.exposure_s, t_stamp = image.stamp_s;
    const Pose T_W_C = motion.T_W_S(t_true) * scenario.stick.T_S_C;
    const Pose T_C_B = T_W_C.inverse() * scenario.T_W_B;
    out.measured.images.push_back({t_stamp, fmt::format("{:06d}.png", image.frame)});
    out.truth_camera_at_images.push_back({t_stamp, T_W_C});
    out.truth_target_in_camera.push_back({t_stamp, T_C_B});
    if (scenario.vision.kind != "oracle") continue;
    if (!vision.in_view(scenario.camera, T_C_B)) {
      ++out.not_delivered["target_not_in_view"];
      continue;
    }
    out.measured.target_in_camera.push_back(
        {t_stamp, perturb_pose(T_C_B, vision.noise, vision_translation, vision_rotation)});
  }
}

SimulatedDataset simulate(const Scenario& scenario, int index, ImuStreams imu_streams) {
  check_dataset_index(scenario, index);
  SimulatedDataset out;
  out.index = index;
  out.seed = dataset_seed(scenario.seed, index);
  out.duration_s = scenario.durations_s[index - 1];
  out.T_H1_C = scenario.stick.T_S_H1.inverse() * scenario.stick.T_S_C;
  out.T_H2_C = scenario.stick.T_S_H2.inverse() * scenario.stick.T_S_C;
  out.T_W_B = scenario.T_W_B;
  out.measured.metadata.camera = scenario.camera;
  out.measured.metadata.tracking_hz = scenario.rates.tracking_hz;
  out.measured.metadata.camera_hz = scenario.rates.camera_hz;

  const auto motion = make_motion(scenario, out.seed);
  auto noise_1 = make_tracker_noise(scenario);
  auto noise_2 = make_tracker_noise(scenario);
  NoiseStreams streams_1(out.seed, 1), streams_2(out.seed, 2);
  noise_1->attach({scenario, *motion, 1, out.seed, out.duration_s});
  noise_2->attach({scenario, *motion, 2, out.seed, out.duration_s});

  // Tracking stamps k / rate, computed from k (not accumulated) so they are exact.
  const long samples = static_cast<long>(std::floor(out.duration_s * scenario.rates.tracking_hz + 1e-9)) + 1;
  for (Trajectory* t : {&out.truth_stick, &out.truth_controller_1, &out.truth_controller_2, &out.truth_camera,
                        &out.measured.controller_1, &out.measured.controller_2}) {
    t->reserve(static_cast<size_t>(samples));
  }
  // The delivered samples are the pose stream in its order; only their covariances, when
  // the tracker gives any, need keeping beside it (SimulatedDataset::delivered).
  std::vector<std::pair<size_t, Matrix6d>> covariances;
  size_t delivered_count = 0;
  for (long k = 0; k < samples; ++k) {
    if (k % 1024 == 0) {
      system::throw_if_interrupted();  // Ctrl-C: stop within ~4 s of simulated data
      system::report_progress(static_cast<double>(k) / static_cast<double>(samples));
    }
    const double t = static_cast<double>(k) / scenario.rates.tracking_hz;
    const Pose T_W_S = motion->T_W_S(t);
    const Pose T_W_H1 = T_W_S * scenario.stick.T_S_H1;
    const Pose T_W_H2 = T_W_S * scenario.stick.T_S_H2;
    out.truth_stick.push_back({t, T_W_S});
    out.truth_controller_1.push_back({t, T_W_H1});
    out.truth_controller_2.push_back({t, T_W_H2});
    out.truth_camera.push_back({t, T_W_S * scenario.stick.T_S_C});
    for (int device = 1; device <= 2; ++device) {
      PoseSample truth{t, device, device == 1 ? T_W_H1 : T_W_H2, std::nullopt, true};
      TrackerNoiseModel& noise = device == 1 ? *noise_1 : *noise_2;
      auto measured = noise.measure(truth, device == 1 ? streams_1 : streams_2);
      for (PoseSample& fix : noise.take_optical_fixes()) {
        fix.device = device;
        out.measured.optical_fixes[device].push_back(std::move(fix));
      }
      if (!measured) {
        ++out.not_delivered[fmt::format("controller_{}_dropout", device)];
      } else if (!measured->valid) {
        ++out.not_delivered[fmt::format("controller_{}_invalid", device)];
      } else {
        (device == 1 ? out.measured.controller_1 : out.measured.controller_2).push_back({t, measured->T_W_H});
        if (measured->covariance) covariances.emplace_back(delivered_count, *measured->covariance);
        ++delivered_count;
      }
    }
  }

  if (!covariances.empty()) {
    out.delivered = out.measured.pose_stream();
    for (const auto& [k, covariance] : covariances) out.delivered[k].covariance = covariance;
  }

  const imu::ImuConfig imu_config = imu::imu_config(scenario);
  for (const int device : imu_config.devices) {
    if (imu_streams == ImuStreams::kSkip) break;
    imu::ImuModel model = imu::make_imu(imu_config.parameters, out.seed, device);
    const Pose T_S_I = imu::T_S_I(scenario, device);
    std::vector<ImuSample>& samples = out.measured.imu[device];
    const long count = static_cast<long>(std::floor(out.duration_s * imu_config.parameters.rate_hz + 1e-9)) + 1;
    samples.reserve(static_cast<size_t>(count));
    GridKinematics grid(*motion, imu_config.parameters.rate_hz, T_S_I);
    for (long k = 0; k < count; ++k) {
      const double t = static_cast<double>(k) / imu_config.parameters.rate_hz;
      samples.push_back(model.sample(grid.at(k), t, device));
    }
  }

  simulate_images(scenario, index, *motion, out);
  return out;
}

namespace {

/// The camera's true kinematics at the tracking stamps k / tracking_hz, from the motion
/// (made here, when a dataset is written, not by every simulate()).
std::string kinematics_csv(const SimulatedDataset& d, const Scenario& scenario) {
  const auto motion = make_motion(scenario, d.seed);
  GridKinematics grid(*motion, scenario.rates.tracking_hz, scenario.stick.T_S_C);
  const Trajectory& stamps = d.truth_camera;
  std::string out = "t_s,vx_W,vy_W,vz_W,ax_W,ay_W,az_W,wx_C,wy_C,wz_C,alphax_C,alphay_C,alphaz_C\n";
  for (size_t i = 0; i < stamps.size(); ++i) {
    const Kinematics k = grid.at(static_cast<long>(i));
    fmt::format_to(std::back_inserter(out),
                   "{:.9f},{:.12g},{:.12g},{:.12g},{:.12g},{:.12g},{:.12g},"
                   "{:.12g},{:.12g},{:.12g},{:.12g},{:.12g},{:.12g}\n",
                   stamps[i].t_s, k.v_W.x(), k.v_W.y(), k.v_W.z(), k.a_W.x(), k.a_W.y(), k.a_W.z(), k.omega_F.x(),
                   k.omega_F.y(), k.omega_F.z(), k.alpha_F.x(), k.alpha_F.y(), k.alpha_F.z());
  }
  return out;
}

}  // namespace

Dataset dataset_to_write(const SimulatedDataset& d, const Scenario& scenario) {
  Dataset out = d.measured;
  DatasetMetadata& m = out.metadata;
  m.source = "simulation";
  m.camstick_version = version();
  m.commit = git_commit();
  m.tracking_hz = scenario.rates.tracking_hz;
  m.camera_hz = scenario.rates.camera_hz;
  m.camera = scenario.camera;
  m.stick = StickDesign{scenario.stick.T_S_H1, scenario.stick.T_S_H2, scenario.stick.T_S_C};
  SimulationInfo s;
  s.scenario_name = scenario.name;
  s.scenario_file = scenario.file;
  s.scenario_seed = scenario.seed;
  s.dataset_index = d.index;
  s.dataset_seed = d.seed;
  s.duration_s = d.duration_s;
  s.tracker_noise_profile = scenario.tracker_noise.kind;
  s.vision_profile = scenario.vision.kind;
  s.not_delivered = d.not_delivered;
  m.simulation = std::move(s);
  EmbeddedScenario embedded;
  embedded.text = scenario.source_text;
  m.scenario = std::move(embedded);
  DatasetTruth truth;
  truth.controller_1 = d.truth_controller_1;
  truth.controller_2 = d.truth_controller_2;
  truth.camera = d.truth_camera;
  truth.camera_at_images = d.truth_camera_at_images;
  truth.T_H1_C = d.T_H1_C;
  truth.T_H2_C = d.T_H2_C;
  truth.T_W_B = d.T_W_B;
  truth.has_handeye = truth.has_target = true;
  truth.extra_files["camera_kinematics.csv"] = kinematics_csv(d, scenario);
  out.truth = std::move(truth);
  return out;
}

void validate_embedded_sections(const Scenario& scenario) {
  // parse_scenario reads the calibration and fusion sections; the target is kept raw for
  // the vision stage: read it here, so that a bad one fails `simulate`, not a later `detect`.
  if (scenario.target && !scenario.target.IsNull()) vision::read_target_section(scenario.target, scenario.source);
}

void write_dataset(const SimulatedDataset& d, const Scenario& scenario, const std::filesystem::path& dir) {
  validate_embedded_sections(scenario);
  const std::string origin = fmt::format("camstick {} ({}), scenario {}, dataset {}, seed {}", version(), git_commit(),
                                         scenario.name, d.index, d.seed);
  io::write_dataset(dataset_to_write(d, scenario), dir, origin);
}

}  // namespace camstick::sim
