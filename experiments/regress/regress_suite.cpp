#include "experiments/regress/regress_suite.h"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "core/io/atomic_file.h"
#include "core/system/spawn.h"
#include "experiments/parallel.h"
#include "experiments/sweep/sweep_pipeline.h"

namespace camstick::experiments::regress {
namespace {

struct Case {
  std::string name, what, scenario;
  std::vector<config::Override> overrides;
  sweep::Pipeline pipeline;
  std::vector<std::string> metrics;
};

sweep::Pipeline fusion_pipeline(const std::string& filter) {
  sweep::Pipeline p;
  p.fuse = true;
  p.filter = filter;
  return p;
}

sweep::Pipeline calibration_pipeline() {
  sweep::Pipeline p;
  p.calibrate = true;
  return p;
}

/// The suite. Short runs (20 s square, 40 s hand-eye motion) keep it within seconds; the
/// quantities are E1-E6's, not their paper-length values.
std::vector<Case> cases() {
  const std::vector<config::Override> square20 = {{"datasets.count", "1"}, {"datasets.durations_s", "[20]"}};
  const auto with = [](std::vector<config::Override> base, std::vector<config::Override> more) {
    base.insert(base.end(), more.begin(), more.end());
    return base;
  };
  const std::vector<config::Override> handeye40 = {{"datasets.count", "1"},
                                                   {"datasets.durations_s", "[40]"},
                                                   {"calibration.set_count", "10"},
                                                   {"calibration.set_size", "25"}};
  const std::vector<config::Override> noise2 = {{"tracker_noise.translation_sigma_m", "0.002"},
                                                {"tracker_noise.rotation_sigma_deg", "0.2"},
                                                {"vision.translation_sigma_m", "0.002"},
                                                {"vision.rotation_sigma_deg", "0.2"},
                                                {"calibration.joint_refinement.tracker_translation_sigma_m", "0.002"},
                                                {"calibration.joint_refinement.tracker_rotation_sigma_deg", "0.2"},
                                                {"calibration.joint_refinement.vision_translation_sigma_m", "0.002"},
                                                {"calibration.joint_refinement.vision_rotation_sigma_deg", "0.2"}};
  return {
      {"E1_E3_E4",
       "paper_square 20 s, ESKF, true X_i: controller distance std (E1), camera agreement (E3), fused error (E4)",
       "paper_square.yaml",
       square20,
       fusion_pipeline("eskf"),
       {"controller_distance_std_mm", "camera_agreement_mm", "fusion_mm", "fusion_deg"}},
      {"E4_paper_ukf",
       "paper_square 20 s, the paper's UKF: fused error (E4)",
       "paper_square.yaml",
       square20,
       fusion_pipeline("paper-ukf"),
       {"fusion_mm", "fusion_deg"}},
      {"E2_E3_E5",
       "paper_handeye 40 s, 10 x 25: combination and joint refinement (E2), agreement (E3), T_W_B (E5)",
       "paper_handeye.yaml",
       handeye40,
       calibration_pipeline(),
       {"handeye_combined_mm", "handeye_combined_deg", "handeye_joint_mm", "handeye_joint_deg", "camera_agreement_mm",
        "target_joint_mm"}},
      {"E6",
       "paper_square 20 s, images stamped 13 ms (10 % of a frame) late: error at the images (E6)",
       "paper_square.yaml",
       with(square20, {{"rates.camera_time_offset_s", "0.013"}}),
       fusion_pipeline("eskf"),
       {"fusion_at_images_mm"}},
      {"G_lawnmower",
       "generalisation: underwater lawn-mower 20 s, ESKF with the default options",
       "underwater_lawnmower.yaml",
       square20,
       fusion_pipeline("eskf"),
       {"fusion_mm", "fusion_deg"}},
      {"G_handeye_noise2",
       "generalisation: hand-eye at twice the paper's noise, 40 s, 10 x 25",
       "paper_handeye.yaml",
       with(handeye40, noise2),
       calibration_pipeline(),
       {"handeye_combined_mm", "handeye_joint_mm"}},
  };
}

}  // namespace

std::vector<std::string> accuracy_case_descriptions() {
  std::vector<std::string> out;
  for (const Case& c : cases()) out.push_back(c.name + ": " + c.what);
  return out;
}

AccuracyResult run_accuracy_suite(const std::vector<config::Override>& overrides, int jobs) {
  const std::vector<Case> all = cases();
  std::vector<sweep::SweepDefinition> definitions;
  std::vector<sweep::SweepPoint> points;
  for (const Case& c : all) {
    sweep::SweepDefinition d;
    d.file = "camstick regress";
    d.name = c.name;
    d.scenario = std::filesystem::path(CAMSTICK_SOURCE_DIR) / "scenarios" / c.scenario;
    d.seed = 2026;
    d.seeds = kRegressSeeds;
    d.metrics = c.metrics;
    sweep::SweepPoint p;
    p.overrides = c.overrides;
    p.overrides.insert(p.overrides.end(), overrides.begin(), overrides.end());
    p.pipeline = c.pipeline;
    sweep::check_point(d, p);
    definitions.push_back(std::move(d));
    points.push_back(std::move(p));
  }
  // One task per case and seed; each writes only its own slot.
  std::vector<sweep::RunOutcome> outcomes(all.size() * kRegressSeeds);
  parallel_for(outcomes.size(), jobs, [&](std::size_t t) {
    const std::size_t c = t / kRegressSeeds;
    const int s = static_cast<int>(t % kRegressSeeds);
    outcomes[t] = sweep::run_point(definitions[c], points[c], sweep::run_seed(definitions[c], 0, s));
  });
  AccuracyResult result;
  result.seeds = kRegressSeeds;
  for (std::size_t c = 0; c < all.size(); ++c) {
    for (const std::string& metric : all[c].metrics) {
      const sweep::MetricInfo& info = *sweep::find_metric(metric);
      Quantity q;
      q.unit = info.unit;
      for (int s = 0; s < kRegressSeeds; ++s) q.values.push_back(info.value(outcomes[c * kRegressSeeds + s]));
      for (double v : q.values) q.mean += v / kRegressSeeds;
      for (double v : q.values) q.std += (v - q.mean) * (v - q.mean) / (kRegressSeeds - 1);
      q.std = std::sqrt(q.std);
      result.quantities[all[c].name + "." + metric] = q;
    }
  }
  return result;
}

std::string speed_filter() {
  return fmt::format(
      "^({}|BM_Se3Exp|BM_Se3Log|BM_FilterStep/eskf|BM_FilterStep/paper_ukf|BM_SimulateSquareTwoControllers|"
      "BM_BoardPose)$",
      kReferenceBenchmark);
}

std::vector<std::string> speed_benchmark_arguments() {
  return {"--benchmark_filter=" + speed_filter(), "--benchmark_min_time=0.05",
          "--benchmark_repetitions=" + std::to_string(kSpeedRepetitions),
          "--benchmark_enable_random_interleaving=true"};
}

SpeedResult run_speed_suite(const std::string& bench_binary) {
  const std::filesystem::path out = std::filesystem::temp_directory_path() /
                                    fmt::format("camstick_regress_bench_{}.json", static_cast<long>(::getpid()));
  // The JSON goes to --benchmark_out, not through a redirected stdout: system::run_process
  // opens its stdout_file with O_CLOEXEC, so the child would lose it at exec.
  std::vector<std::string> arguments = speed_benchmark_arguments();
  for (const char* a : {"--benchmark_format=json", "--benchmark_out_format=json"}) arguments.push_back(a);
  arguments.push_back("--benchmark_out=" + out.string());
  system::SpawnOptions spawn;
  spawn.stdout_file = "/dev/null";
  const auto result = system::run_process(std::filesystem::absolute(bench_binary), arguments, spawn);
  const std::string text = std::filesystem::exists(out) ? io::read_file(out) : "";
  std::filesystem::remove(out);
  if (!result.exited_ok()) throw std::runtime_error(fmt::format("{}: {}", bench_binary, result.describe()));
  return speed_from_benchmark_json(text, bench_binary);
}

SpeedResult speed_from_benchmark_json(const std::string& json_text, const std::string& source) {
  const nlohmann::json json = nlohmann::json::parse(json_text);
  SpeedResult r;
  r.reference = kReferenceBenchmark;
  for (const auto& b : json.at("benchmarks")) {
    if (b.value("run_type", "iteration") != "iteration") continue;  // mean, median, stddev, cv
    if (b.value("error_occurred", false)) {
      // Its time is 0: as a minimum it would read as a speed-up.
      throw std::runtime_error(fmt::format("{}: benchmark {} failed: {}", source, b.value("name", std::string("?")),
                                           b.value("error_message", std::string("no message"))));
    }
    const std::string unit = b.value("time_unit", "ns");
    const double scale = unit == "ms" ? 1e6 : unit == "us" ? 1e3 : unit == "s" ? 1e9 : 1.0;
    const double ns = b.at("cpu_time").get<double>() * scale;
    const std::string name = b.value("run_name", b.at("name").get<std::string>());
    const auto [it, first] = r.ns.emplace(name, ns);
    if (!first) it->second = std::min(it->second, ns);
  }
  if (!r.ns.count(r.reference)) throw std::runtime_error(fmt::format("{}: no {} in its output", source, r.reference));
  r.reference_ns = r.ns[r.reference];
  for (const auto& [name, ns] : r.ns) {
    if (name != r.reference) r.ratio[name] = ns / r.reference_ns;
  }
  return r;
}

}  // namespace camstick::experiments::regress
