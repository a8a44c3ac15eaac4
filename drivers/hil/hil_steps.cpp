#include "drivers/hil/hil_steps.h"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <sched.h>
#include <sys/prctl.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <limits>
#include <sstream>
#include <thread>

#include "core/errors.h"
#include "core/fusion/causal_order.h"
#include "core/fusion/dataset_fusion.h"
#include "core/fusion/filter_registry.h"
#include "core/fusion/groundtruth_csv.h"
#include "core/geometry/pose_ops.h"
#include "core/io/atomic_file.h"
#include "core/io/tum.h"
#include "core/system/interrupt.h"
#include "core/system/spawn.h"
#include "drivers/live/process.h"
#include "sim/fault_injection.h"

namespace camstick::drivers::hil {
namespace {

// Sleeps until lead_s before wall_s, then waits actively for wall_s.
void sleep_until_wall(double wall_s, double lead_s) {
  if (lead_s > 0.0) {
    sleep_until_wall(wall_s - lead_s, 0.0);
    // The active wait yields at every turn: the node under test shares the player's CPU
    // (--cpu), and the wait often begins right after a publish (an image or IMU stamp less
    // than the lead after a sample), while the node handles that very message.
    while (wall_now() < wall_s) sched_yield();
    return;
  }
  timespec ts;
  ts.tv_sec = static_cast<time_t>(std::floor(wall_s));
  ts.tv_nsec = static_cast<long>((wall_s - std::floor(wall_s)) * 1e9);
  while (clock_nanosleep(CLOCK_REALTIME, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
}

std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string part; std::getline(in, part, sep);) out.push_back(part);
  return out;
}

double number(const std::string& spec, const std::string& field) {
  try {
    size_t used = 0;
    const double v = std::stod(field, &used);
    if (used == field.size() && std::isfinite(v)) return v;
  } catch (const std::exception&) {
  }
  throw InputError(fmt::format("--inject '{}': '{}' is not a number", spec, field));
}

LatencySummary summarize(std::vector<double> latencies_s) {
  LatencySummary s;
  s.count = static_cast<long>(latencies_s.size());
  if (latencies_s.empty()) return s;
  std::sort(latencies_s.begin(), latencies_s.end());
  const auto at = [&](double q) {
    return 1e3 *
           latencies_s[std::min(latencies_s.size() - 1, static_cast<size_t>(std::ceil(q * latencies_s.size())) - 1)];
  };
  s.p50_ms = at(0.5);
  s.p99_ms = at(0.99);
  s.max_ms = 1e3 * latencies_s.back();
  return s;
}

std::string read_text(const std::filesystem::path& p) {
  try {
    return io::read_file(p);
  } catch (const std::exception&) {
    return "";
  }
}

/// A stamp as the node reads it: through the ns of a message stamp.
double through_ns(double t_s) { return std::isfinite(t_s) ? static_cast<double>(std::llround(t_s * 1e9)) * 1e-9 : t_s; }

/// With the latency settings (--cpu, --player-lead) the player's sleeps end to the
/// microsecond instead of after the default 50 us timer slack; set after the node was
/// spawned, so that the node runs with the slack it has outside the HIL.
class PlayerTimerSlack {
 public:
  explicit PlayerTimerSlack(bool tight) : set_(tight) {
    if (set_) prctl(PR_SET_TIMERSLACK, 1UL);
  }
  ~PlayerTimerSlack() {
    if (set_) prctl(PR_SET_TIMERSLACK, previous_);
  }
  PlayerTimerSlack(const PlayerTimerSlack&) = delete;
  PlayerTimerSlack& operator=(const PlayerTimerSlack&) = delete;

 private:
  unsigned long previous_ = static_cast<unsigned long>(prctl(PR_GET_TIMERSLACK));
  bool set_;
};

}  // namespace

double wall_now() {
  timespec ts;
  clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

void validate(const HilOptions& options) {
  if (!(options.duration_s > 1.0)) {
    throw InputError(fmt::format("--duration {} (expected more than 1 s)", options.duration_s));
  }
  if (!(options.merge_max_wait_s >= 1e-4 && options.merge_max_wait_s <= 10.0)) {
    throw InputError(fmt::format("--merge-max-wait {} (expected in [0.0001, 10] s)", options.merge_max_wait_s));
  }
  if (!(options.rate_factor > 0.0 && options.rate_factor <= 20.0)) {
    throw InputError(fmt::format("--rate-factor {} (expected in (0, 20])", options.rate_factor));
  }
  if (options.out_dir.empty()) throw InputError("hil: an output directory is required");
  if (options.cpu != -1) {
    const std::vector<int> allowed = allowed_cpus();
    if (std::find(allowed.begin(), allowed.end(), options.cpu) == allowed.end()) {
      throw InputError(fmt::format("--cpu {} (expected -1 for no pinning, or a CPU this process may run on: {})",
                                   options.cpu, fmt::join(allowed, ", ")));
    }
  }
  if (!(options.player_lead_s >= 0.0 && options.player_lead_s <= 0.004)) {
    throw InputError(
        fmt::format("--player-lead {} ms (expected in [0, 4] ms, the sample period)", 1e3 * options.player_lead_s));
  }
  fusion::filter_descriptor(options.filter);  // InputError: unknown filter
}

SimulatedRun simulate(const HilOptions& options) {
  SimulatedRun run;
  run.scenario = sim::load_scenario(options.scenario);
  if (options.dataset < 1 || options.dataset > static_cast<int>(run.scenario.durations_s.size())) {
    throw InputError(fmt::format("{}: dataset {} does not exist", options.scenario, options.dataset));
  }
  run.scenario.durations_s[options.dataset - 1] = options.duration_s;
  run.fusion = run.scenario.fusion_options;
  if (options.progress) {
    options.progress(
        fmt::format("hil: simulating {} s of {} (dataset {})", options.duration_s, run.scenario.name, options.dataset));
  }
  run.simulated = sim::simulate(run.scenario, options.dataset);
  return run;
}

OutageWindows OutageWindows::of(double duration_s) {
  return {0.4 * duration_s, 0.5 * duration_s, 0.7 * duration_s, 0.7 * duration_s + 0.3};
}

std::pair<std::string, long> inject_fault(std::vector<PoseSample>& stream, const std::string& spec,
                                          std::uint64_t seed) {
  const std::vector<std::string> f = split(spec, ':');
  const auto need = [&](size_t n, const char* form) {
    if (f.size() != n) throw InputError(fmt::format("--inject '{}' (expected {})", spec, form));
  };
  if (f.empty()) throw InputError("--inject: empty fault");
  const std::string& kind = f[0];
  const auto device = [&] {
    const double d = number(spec, f.at(1));
    if (d != 0 && d != 1 && d != 2) {
      throw InputError(fmt::format("--inject '{}': device {} (expected 0, 1 or 2)", spec, f[1]));
    }
    return static_cast<int>(d);
  };
  const auto probability = [&](size_t i) {
    const double p = number(spec, f.at(i));
    if (p < 0 || p > 1) throw InputError(fmt::format("--inject '{}': probability {} (expected 0..1)", spec, f[i]));
    return p;
  };
  if (kind == "dropout") {
    need(4, "dropout:DEVICE:T0_S:T1_S");
    return {kind, sim::inject_dropout(stream, device(), number(spec, f[2]), number(spec, f[3]))};
  }
  if (kind == "jump") {
    need(5, "jump:DEVICE:T0_S:T1_S:DX_M");
    Pose jump = Pose::Identity();
    jump.translation().x() = number(spec, f[4]);
    return {kind, sim::inject_jump(stream, device(), number(spec, f[2]), number(spec, f[3]), jump)};
  }
  // The faults drawn sample by sample with a probability.
  using Injector = long (*)(std::vector<PoseSample>&, int, double, std::uint64_t);
  const std::map<std::string, Injector> drawn = {{"reorder", sim::inject_reordering},
                                                 {"repeat", sim::inject_repeats},
                                                 {"nan", sim::inject_nans},
                                                 {"invalid", sim::inject_invalid_flags}};
  if (const auto it = drawn.find(kind); it != drawn.end()) {
    need(3, (kind + ":DEVICE:P").c_str());
    return {kind, it->second(stream, device(), probability(2), seed)};
  }
  if (kind == "quaternion") {
    need(4, "quaternion:DEVICE:P:NORM");
    return {kind, sim::inject_non_unit_quaternions(stream, device(), probability(2), number(spec, f[3]), seed)};
  }
  throw InputError(fmt::format(
      "--inject '{}': unknown fault '{}' (expected dropout, jump, reorder, repeat, nan, invalid, quaternion)", spec,
      kind));
}

PlayedInput inject(const HilOptions& options, const SimulatedRun& run) {
  PlayedInput in;
  in.stream = run.simulated.measured.pose_stream();
  in.outage = OutageWindows::of(options.duration_s);
  if (options.outage) {
    in.injected["outage_controller_2"] = sim::inject_dropout(in.stream, 2, in.outage.a0, in.outage.a1);
    in.injected["outage_both"] = sim::inject_dropout(in.stream, 0, in.outage.b0, in.outage.b1);
  }
  for (const std::string& spec : options.faults) {
    const auto [kind, count] = inject_fault(in.stream, spec, run.simulated.seed);
    in.injected[kind] += count;
    if (kind != "dropout" && kind != "jump") in.dataset_like = false;
  }
  in.images = run.simulated.measured.images;
  // A filter that takes IMU samples gets the controllers' IMU streams, as a libsurvive
  // driver publishes them (one sensor_msgs/Imu topic per controller).
  if (fusion::filter_descriptor(options.filter).uses_imu) {
    for (const ImuSample& s : run.simulated.measured.imu_stream()) {
      if (s.device == 1 || s.device == 2) in.imu.push_back(s);
    }
    if (in.imu.empty()) {
      throw InputError(fmt::format("{}: filter {} needs IMU streams, and the scenario has no `imu:` devices 1 or 2",
                                   options.scenario, options.filter));
    }
  }
  for (const ImuSample& s : in.imu) in.imu_devices.insert(s.device);
  return in;
}

HilReport report_of_run(const HilOptions& options, const PlayedInput& input) {
  HilReport report;
  report.scenario = options.scenario;
  report.duration_s = options.duration_s;
  report.rate_factor = options.rate_factor;
  report.faults = options.faults;
  report.injected = input.injected;
  report.filter = options.filter;
  report.cpu = options.cpu;
  report.player_lead_s = options.player_lead_s;
  if (!input.imu_devices.empty()) report.merge_max_wait_s = options.merge_max_wait_s;
  return report;
}

NodeConfig node_config(const HilOptions& options, const SimulatedRun& run, const PlayedInput& input,
                       const std::filesystem::path& calibration_file, const std::filesystem::path& node_out) {
  NodeConfig c;
  c.input = NodeConfig::Input::kTf;
  c.world_frame = "world";
  c.controller_frames = {"controller_1", "controller_2"};
  c.camera_topic = "/camera/camera_info";
  c.camera_kind = NodeConfig::CameraKind::kCameraInfo;
  c.calibration = calibration_file.string();
  c.filter = options.filter;
  c.output_topic = "/camstick/camera_pose";
  c.out_dir = node_out.string();
  c.write_period_s = 5.0;
  if (!input.imu_devices.empty()) {
    for (int d = 1; d <= 2; ++d)
      c.imu_topics[d - 1] = input.imu_devices.count(d) ? fmt::format("/controller_{}/imu", d) : "";
    c.merge_max_wait_s = options.merge_max_wait_s;
  }
  c.fusion = run.fusion;
  c.fusion.history_size = c.default_history_size();
  return c;
}

CalibrationFile write_node_inputs(const std::filesystem::path& out, const SimulatedRun& run, const NodeConfig& config) {
  std::filesystem::create_directories(out);
  std::filesystem::remove_all(config.out_dir);
  CalibrationFile calibration;
  calibration.T_H1_C = run.simulated.T_H1_C;
  calibration.T_H2_C = run.simulated.T_H2_C;
  calibration.method = "truth of the simulation (hil)";
  io::write_calibration(config.calibration, calibration);
  io::write_file_atomically(out / "node.yaml", config.to_yaml());
  return calibration;
}

std::string node_program(const HilOptions& options) {
  if (!options.node_binary.empty()) return options.node_binary;
  // The launcher sets the malloc tunables in one exec; this program started directly would
  // load its libraries twice (cli/heap_tunables.h).
  std::vector<char> buffer(4096);
  const ssize_t n = ::readlink("/proc/self/exe", buffer.data(), buffer.size() - 1);
  if (n <= 0) throw std::runtime_error("cannot find this program's path (/proc/self/exe)");
  const std::filesystem::path self(std::string(buffer.data(), static_cast<size_t>(n)));
  const std::filesystem::path launcher = self.parent_path() / "camstick";
  if (self.filename() != "camstick" && ::access(launcher.c_str(), X_OK) == 0) return launcher.string();
  return self.string();
}

pid_t spawn_node(const std::string& program, const std::filesystem::path& out,
                 const std::map<std::string, std::string>& environment,
                 const std::vector<std::string>& extra_arguments) {
  std::vector<std::string> argv = {program, "node", "--config", (out / "node.yaml").string()};
  argv.insert(argv.end(), extra_arguments.begin(), extra_arguments.end());
  return spawn_process(argv, environment, out / "node.stdout", out / "node.stderr");
}

std::string node_stderr(const std::filesystem::path& out) { return read_text(out / "node.stderr"); }

void wait_for_node(NodeGuard& guard, const std::function<bool()>& ready, double timeout_s, const std::string& what,
                   const std::filesystem::path& out) {
  const double deadline = wall_now() + timeout_s;
  while (!ready()) {
    if (wait_process(guard.pid, 0.0) != -1) {
      guard.running = false;
      throw std::runtime_error("the node under test exited before it could " + what + ": " + node_stderr(out));
    }
    if (wall_now() > deadline) {
      throw std::runtime_error(
          fmt::format("the node under test did not {} within {} s: {}", what, timeout_s, node_stderr(out)));
    }
    system::throw_if_interrupted();
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

std::vector<PlayEvent> play_order(const PlayedInput& input) {
  // Arrival order is the stream's order (reordered faults stay reordered), with the images
  // and IMU samples where the causal ordering rule puts them, as offline fuse reads them.
  // (A merge, not a sort: samples must keep their order whatever their stamps.)
  std::vector<PlayEvent> events;
  events.reserve(input.stream.size() + input.images.size() + input.imu.size());
  std::vector<double> image_times_s;
  for (const ImageStamp& image : input.images) image_times_s.push_back(image.t_s);
  using Kind = PlayEvent::Kind;
  fusion::visit_in_causal_order(
      input.stream, nullptr, input.imu, image_times_s,
      [&](size_t k) {
        events.push_back({input.stream[k].t_s, Kind::kSample, k});
      },
      [&](size_t i) {
        events.push_back({input.imu[i].t_s, Kind::kImu, i});
      },
      [&](size_t q) {
        events.push_back({input.images[q].t_s, Kind::kImage, q});
      });
  return events;
}

PlayLog play(const HilOptions& options, const PlayedInput& input, const std::vector<PlayEvent>& events,
             const Publisher& publish, HilReport& report) {
  const auto say = [&](const std::string& line) {
    if (options.progress) options.progress(line);
  };
  PlayLog log;
  const std::int64_t origin_s = static_cast<std::int64_t>(std::ceil(wall_now() + 0.3));
  log.origin_ns = origin_s * 1000000000LL;
  log.publish_wall_s.assign(input.stream.size(), 0.0);
  log.player_late_s.reserve(input.stream.size());
  double t_max = 0;
  for (const PlayEvent& e : events) t_max = std::max(t_max, std::isfinite(e.t_s) ? e.t_s : 0.0);
  say(fmt::format("hil: playing {} samples, {} IMU samples and {} image stamps, {:.0f} s at rate factor {}",
                  input.stream.size(), input.imu.size(), input.images.size(), t_max / options.rate_factor,
                  options.rate_factor));
  double next_progress = wall_now() + 10.0;
  const double play_start = static_cast<double>(origin_s);
  double newest_played_t = -std::numeric_limits<double>::infinity();
  const PlayerTimerSlack slack(options.cpu >= 0 || options.player_lead_s > 0.0);
  for (const PlayEvent& e : events) {
    const double t = std::isfinite(e.t_s) ? e.t_s : 0.0;
    const double due_wall = play_start + t / options.rate_factor;
    sleep_until_wall(due_wall, options.player_lead_s);
    system::throw_if_interrupted();  // Ctrl-C: the caller's guards stop the node and the master
    if (e.kind == PlayEvent::Kind::kImu) {
      publish.imu(input.imu[e.index], log.origin_ns);
      ++report.imu_played;
      continue;
    }
    if (e.kind == PlayEvent::Kind::kImage) {
      publish.image(input.images[e.index], log.origin_ns);
      continue;
    }
    const PoseSample& s = input.stream[e.index];
    const double published = wall_now();  // the latency includes the publish call itself
    log.publish_wall_s[e.index] = published;
    // The wake-up: the publish after the sample's scheduled time (a reordered sample is
    // late by design and does not count).
    if (!(t < newest_played_t)) log.player_late_s.push_back(published - due_wall);
    newest_played_t = std::max(newest_played_t, t);
    log.samples_at_stamp[publish.sample(s, log.origin_ns)].push_back(e.index);
    ++report.played[s.device - 1];
    if (published >= next_progress) {
      say(fmt::format("hil: {:.0f} % played, {:.0f} s to go", 100.0 * t / t_max, (t_max - t) / options.rate_factor));
      next_progress += 10.0;
    }
  }
  report.images_played = static_cast<long>(input.images.size());
  report.player_late = summarize(log.player_late_s);
  return log;
}

void take_node_summary(const NodeSummary& summary, const std::vector<RecordedPose>& recorded, HilReport& report) {
  report.node_received[0] = summary.samples_received[0];
  report.node_received[1] = summary.samples_received[1];
  report.dropped = report.played[0] + report.played[1] - report.node_received[0] - report.node_received[1];
  report.node_rejected = summary.rejected_by_reason;
  report.node_out_of_order = report.node_rejected["out_of_order"];
  report.fused_published = summary.published;
  report.fused_recorded = static_cast<long>(recorded.size());
  for (size_t k = 1; k < recorded.size(); ++k)
    report.fused_reordered += recorded[k].stamp_ns < recorded[k - 1].stamp_ns;
  report.images_answered = summary.images_answered;
  report.images_valid = summary.images_valid;
  report.node_imu_received = summary.imu_received;
  report.node_imu_not_used = summary.imu_not_used;
  report.node_merge_timed_out = summary.merge_timed_out;
  report.node_merge_misordered = summary.merge_misordered;
  report.node_cpus = summary.cpus;
  report.node_latency = summary.latency;
  report.node_in_node = summary.in_node;
}

OfflineReference offline_reference(const PlayedInput& input, const CalibrationFile& calibration,
                                   const NodeConfig& config) {
  std::vector<PoseSample> played = input.stream;
  for (PoseSample& s : played) {
    s.t_s = through_ns(s.t_s);
    if (!s.valid) s.T_W_H.translation().x() = std::numeric_limits<double>::quiet_NaN(), s.valid = true;
  }
  std::vector<ImageStamp> played_images = input.images;
  for (ImageStamp& i : played_images) i.t_s = through_ns(i.t_s);
  std::vector<ImuSample> played_imu = input.imu;
  for (ImuSample& i : played_imu) i.t_s = through_ns(i.t_s);
  OfflineReference out;
  fusion::DatasetFusion f;
  if (input.dataset_like) {
    Dataset d;
    for (const PoseSample& s : played) (s.device == 1 ? d.controller_1 : d.controller_2).push_back({s.t_s, s.T_W_H});
    d.images = played_images;
    for (const ImuSample& i : played_imu) d.imu[i.device].push_back(i);
    f = fusion::fuse_dataset(d, calibration, config.fusion, config.filter, false);
    out.call = "fuse_dataset (camstick fuse)";
  } else {
    std::vector<double> image_stamps_s;
    for (const ImageStamp& i : played_images) image_stamps_s.push_back(i.t_s);
    f = fusion::fuse_at_tracking_and_images(played, played_imu, image_stamps_s, calibration.T_H1_C, calibration.T_H2_C,
                                            config.fusion, config.filter, false);
    out.call = "fuse (the stream call of camstick fuse)";
  }
  out.at_tracking = std::move(f.at_tracking);
  out.at_images = std::move(f.at_images);
  return out;
}

void compare(const OfflineReference& offline, const std::vector<RecordedPose>& recorded,
             const std::filesystem::path& node_out, const SimulatedRun& run, std::int64_t origin_ns,
             HilReport& report) {
  report.offline_call = offline.call;
  // Stamp by stamp: the last fused message of each stamp (what `fuse` answers there) and
  // the node's camera.tum.
  std::map<std::int64_t, Pose> live, from_file;
  for (const RecordedPose& r : recorded) live[r.stamp_ns] = r.T_W_C;
  for (const StampedPose& p : io::read_tum(node_out / "camera.tum")) {
    from_file[origin_ns + std::llround(p.t_s * 1e9)] = p.pose;
  }
  for (const std::map<std::int64_t, Pose>* got : {&live, &from_file}) {
    for (const fusion::CameraEstimate& e : offline.at_tracking) {
      const auto it = got->find(origin_ns + std::llround(e.t_s * 1e9));
      if ((it != got->end()) != e.valid) {
        ++report.equality_mismatched_validity;
        continue;
      }
      if (it == got->end()) continue;
      const PoseError err = pose_error(e.T_W_C, it->second);
      report.equality_max_translation_m = std::max(report.equality_max_translation_m, err.translation_m);
      report.equality_max_rotation_rad = std::max(report.equality_max_rotation_rad, err.rotation_rad);
      ++report.equality_compared;
    }
  }
  const auto csv = node_out / "groundtruth_per_image.csv";
  const std::vector<fusion::GroundTruthRow> rows = fusion::parse_groundtruth_csv(read_text(csv), csv.string());
  const std::vector<fusion::CameraEstimate>& at_images = offline.at_images;
  double sum_t = 0, sum_r = 0;
  long n_truth = 0;
  for (size_t k = 0; k < rows.size() && k < at_images.size(); ++k) {
    if (rows[k].valid != at_images[k].valid) {
      ++report.equality_images_mismatched_validity;
      continue;
    }
    if (!rows[k].valid) continue;
    const PoseError err = pose_error(at_images[k].T_W_C, rows[k].T_W_C);
    report.equality_images_max_translation_m = std::max(report.equality_images_max_translation_m, err.translation_m);
    report.equality_images_max_rotation_rad = std::max(report.equality_images_max_rotation_rad, err.rotation_rad);
    ++report.equality_images_compared;
    const PoseError truth = pose_error(run.simulated.truth_camera_at_images[k].pose, rows[k].T_W_C);
    sum_t += truth.translation_m;
    sum_r += truth.rotation_rad;
    report.truth_max_translation_mm = std::max(report.truth_max_translation_mm, 1e3 * truth.translation_m);
    report.truth_max_rotation_deg = std::max(report.truth_max_rotation_deg, truth.rotation_rad * 180.0 / M_PI);
    ++n_truth;
  }
  if (rows.size() != at_images.size()) {
    report.equality_images_mismatched_validity +=
        static_cast<long>(std::max(rows.size(), at_images.size()) - std::min(rows.size(), at_images.size()));
  }
  if (n_truth > 0) {
    report.truth_mean_translation_mm = 1e3 * sum_t / n_truth;
    report.truth_mean_rotation_deg = sum_r / n_truth * 180.0 / M_PI;
  }
}

std::vector<double> latency(const std::vector<RecordedPose>& recorded, const PlayLog& log,
                            const std::filesystem::path& out, HilReport& report) {
  std::vector<double> latencies;
  std::string csv = "stamp_ns,publish_wall_s,receive_wall_s,latency_ms\n";
  std::map<std::int64_t, size_t> seen_at_stamp;
  for (const RecordedPose& r : recorded) {
    const auto it = log.samples_at_stamp.find(r.stamp_ns);
    if (it == log.samples_at_stamp.end()) continue;
    const size_t k = std::min(seen_at_stamp[r.stamp_ns]++, it->second.size() - 1);
    const double published = log.publish_wall_s[it->second[k]];
    latencies.push_back(r.receive_wall_s - published);
    csv += fmt::format("{},{:.6f},{:.6f},{:.4f}\n", r.stamp_ns, published, r.receive_wall_s,
                       1e3 * (r.receive_wall_s - published));
  }
  report.latency = summarize(latencies);
  io::write_file_atomically(out / "latency.csv", csv);
  return latencies;
}

void outage(const PlayedInput& input, const PlayLog& log, const std::vector<RecordedPose>& recorded,
            const std::vector<DiagnosticRecord>& diagnostics, const std::filesystem::path& node_out, double timeout_s,
            HilReport& report) {
  const OutageWindows& w = input.outage;
  std::set<std::int64_t> stamps_in_a, published;
  for (const PoseSample& s : input.stream) {
    if (s.t_s >= w.a0 && s.t_s < w.a1) stamps_in_a.insert(log.origin_ns + std::llround(s.t_s * 1e9));
  }
  for (const RecordedPose& r : recorded) published.insert(r.stamp_ns);
  report.one_controller_window_expected = static_cast<long>(stamps_in_a.size());
  for (const std::int64_t ns : published) report.one_controller_window_published += stamps_in_a.count(ns);
  double last_before = -1, first_after = -1, t_first_after = 0;
  for (size_t k = 0; k < input.stream.size(); ++k) {
    if (input.stream[k].t_s < w.b0) last_before = std::max(last_before, log.publish_wall_s[k]);
    if (input.stream[k].t_s >= w.b1 && first_after < 0) {
      first_after = log.publish_wall_s[k];
      t_first_after = input.stream[k].t_s;
    }
  }
  for (const DiagnosticRecord& r : diagnostics) {
    if (r.wall_s > last_before && r.values.count("valid") && r.values.at("valid") == "false") {
      report.invalid_after_s = r.wall_s - last_before;
      break;
    }
  }
  const std::int64_t back_ns = log.origin_ns + std::llround(t_first_after * 1e9);
  for (const RecordedPose& r : recorded) {
    if (r.stamp_ns >= back_ns) {
      report.recovery_after_s = r.receive_wall_s - first_after;
      break;
    }
  }
  const auto csv = node_out / "groundtruth_per_image.csv";
  const std::vector<fusion::GroundTruthRow> rows = fusion::parse_groundtruth_csv(read_text(csv), csv.string());
  for (size_t k = 0; k < input.images.size() && k < rows.size(); ++k) {
    if (input.images[k].t_s >= w.b0 + timeout_s && input.images[k].t_s < w.b1) {
      ++report.outage_images;
      report.outage_images_invalid += rows[k].valid ? 0 : 1;
    }
  }
}

void verdict(const HilOptions& options, HilReport& report) {
  const auto fail = [&](const std::string& why) { report.failures.push_back(why); };
  if (report.equality_mismatched_validity > 0 || report.equality_images_mismatched_validity > 0) {
    fail("the node and the offline fusion disagree on which estimates are valid");
  }
  if (report.equality_max_translation_m > 1e-9 || report.equality_max_rotation_rad > 1e-9 ||
      report.equality_images_max_translation_m > 1e-9 || report.equality_images_max_rotation_rad > 1e-9) {
    fail("the node's poses differ from the offline fusion by more than 1e-9");
  }
  if (options.cpu >= 0 && report.node_cpus != std::vector<int>{options.cpu}) {
    fail(fmt::format("the node was to run on CPU {} and may run on CPUs {}", options.cpu,
                     fmt::join(report.node_cpus, ", ")));
  }
  if (report.dropped != 0) fail(fmt::format("{} played samples did not reach the node", report.dropped));
  if (report.node_imu_received != report.imu_played) {
    fail(fmt::format("{} IMU samples played, {} reached the node", report.imu_played, report.node_imu_received));
  }
  if (report.fused_recorded != report.fused_published) {
    fail(fmt::format("{} fused poses published, {} received", report.fused_published, report.fused_recorded));
  }
  if (options.outage) {
    if (report.one_controller_window_published < report.one_controller_window_expected) {
      fail("the fused pose did not continue on one controller");
    }
    if (report.invalid_after_s < 0) fail("the node never said the pose was invalid while both controllers were gone");
    if (report.recovery_after_s < 0) fail("no fused pose after the controllers came back");
    if (report.outage_images_invalid != report.outage_images) fail("images during the outage were not all invalid");
  }
  report.passed = report.failures.empty();
}

void plot_latency(const HilOptions& options, const SimulatedRun& run, const std::filesystem::path& out,
                  HilReport& report) {
  system::SpawnOptions spawn;
  spawn.stderr_file = out / "plot.stderr";
  const system::SpawnResult plotted =
      system::run_process(system::python_interpreter(CAMSTICK_PYTHON),
                          {std::string(CAMSTICK_SOURCE_DIR) + "/drivers/hil/plot_latency.py",
                           (out / "latency.csv").string(), (out / "latency.png").string(),
                           fmt::format("camstick hil {}: {} s at 2 x {} Hz, rate factor {}", run.scenario.name,
                                       options.duration_s, run.scenario.rates.tracking_hz, options.rate_factor)},
                          spawn);
  if (!plotted.exited_ok()) {
    report.failures.push_back("the latency plot failed: " + read_text(out / "plot.stderr"));
    report.passed = false;
  }
}

}  // namespace camstick::drivers::hil
