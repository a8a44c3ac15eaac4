#include "drivers/hil/hil.h"

#include <diagnostic_msgs/DiagnosticArray.h>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Imu.h>
#include <tf2_msgs/TFMessage.h>
#include <sched.h>
#include <sys/prctl.h>
#include <time.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <condition_variable>
#include <cstring>
#include <filesystem>
#include <limits>
#include <mutex>
#include <set>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "core/errors.h"
#include "core/fusion/dataset_fusion.h"
#include "core/fusion/filter_registry.h"
#include "core/fusion/groundtruth_csv.h"
#include "core/fusion/fusion_yaml.h"
#include "core/fusion/offline_fusion.h"
#include "core/geometry/pose_ops.h"
#include "core/io/atomic_file.h"
#include "core/io/calibration_file.h"
#include "core/io/tum.h"
#include "core/system/interrupt.h"
#include "core/system/spawn.h"
#include "drivers/ros1/conversions.h"
#include "drivers/ros1/process.h"
#include "sim/fault_injection.h"
#include "sim/scenario.h"
#include "sim/simulator.h"

namespace camstick::drivers {
namespace {

std::mutex g_client_mutex;
std::string g_client_uri;

double wall_now() { return ros::WallTime::now().toSec(); }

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

/// Applies one fault spec to the stream; returns kind and count.
std::pair<std::string, long> inject(std::vector<PoseSample>& stream, const std::string& spec, std::uint64_t seed) {
  const std::vector<std::string> f = split(spec, ':');
  const auto need = [&](size_t n, const char* form) {
    if (f.size() != n) throw InputError(fmt::format("--inject '{}' (expected {})", spec, form));
  };
  if (f.empty()) throw InputError("--inject: empty fault");
  const std::string& kind = f[0];
  const auto device = [&] {
    const double d = number(spec, f.at(1));
    if (d != 0 && d != 1 && d != 2) throw InputError(fmt::format("--inject '{}': device {} (expected 0, 1 or 2)", spec, f[1]));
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
  if (kind == "reorder") {
    need(3, "reorder:DEVICE:P");
    return {kind, sim::inject_reordering(stream, device(), probability(2), seed)};
  }
  if (kind == "repeat") {
    need(3, "repeat:DEVICE:P");
    return {kind, sim::inject_repeats(stream, device(), probability(2), seed)};
  }
  if (kind == "nan") {
    need(3, "nan:DEVICE:P");
    return {kind, sim::inject_nans(stream, device(), probability(2), seed)};
  }
  if (kind == "invalid") {
    need(3, "invalid:DEVICE:P");
    return {kind, sim::inject_invalid_flags(stream, device(), probability(2), seed)};
  }
  if (kind == "quaternion") {
    need(4, "quaternion:DEVICE:P:NORM");
    return {kind, sim::inject_non_unit_quaternions(stream, device(), probability(2), number(spec, f[3]), seed)};
  }
  throw InputError(fmt::format("--inject '{}': unknown fault '{}' (expected dropout, jump, reorder, repeat, nan, invalid, quaternion)",
                               spec, kind));
}

LatencySummary summarize(std::vector<double> latencies_s) {
  LatencySummary s;
  s.count = static_cast<long>(latencies_s.size());
  if (latencies_s.empty()) return s;
  std::sort(latencies_s.begin(), latencies_s.end());
  const auto at = [&](double q) {
    return 1e3 * latencies_s[std::min(latencies_s.size() - 1, static_cast<size_t>(std::ceil(q * latencies_s.size())) - 1)];
  };
  s.p50_ms = at(0.5);
  s.p99_ms = at(0.99);
  s.max_ms = 1e3 * latencies_s.back();
  return s;
}

struct Recorded {
  double receive_wall_s;
  std::int64_t stamp_ns;
  Pose T_W_C;
};

/// The program to start as the node: the launcher `camstick` beside this executable when
/// there is one (it sets the malloc tunables in one exec; this program started directly would
/// load its libraries twice, cli/heap_tunables.h), else this executable itself.
std::string own_executable() {
  std::vector<char> buffer(4096);
  const ssize_t n = ::readlink("/proc/self/exe", buffer.data(), buffer.size() - 1);
  if (n <= 0) throw std::runtime_error("cannot find this program's path (/proc/self/exe)");
  const std::filesystem::path self(std::string(buffer.data(), static_cast<size_t>(n)));
  const std::filesystem::path launcher = self.parent_path() / "camstick";
  if (self.filename() != "camstick" && ::access(launcher.c_str(), X_OK) == 0) return launcher.string();
  return self.string();
}

std::string read_text(const std::filesystem::path& p) {
  try {
    return io::read_file(p);
  } catch (const std::exception&) {
    return "";
  }
}

}  // namespace

void start_ros_client(const std::string& master_uri) {
  std::lock_guard<std::mutex> lock(g_client_mutex);
  if (!g_client_uri.empty()) {
    if (g_client_uri != master_uri) {
      throw std::runtime_error(fmt::format("the ROS client of this process runs on {}; cannot switch to {}", g_client_uri,
                                           master_uri));
    }
    return;
  }
  ros::M_string remappings{{"__master", master_uri}, {"__hostname", "localhost"}};
  ros::init(remappings, "camstick_hil",
            ros::init_options::AnonymousName | ros::init_options::NoSigintHandler | ros::init_options::NoRosout);
  if (!ros::master::check()) throw std::runtime_error("no ROS master at " + master_uri);
  ros::start();
  g_client_uri = master_uri;
}

struct DiagnosticsListener::Impl {
  ros::CallbackQueue queue;
  ros::NodeHandle nh;
  ros::Subscriber subscriber;
  std::unique_ptr<ros::AsyncSpinner> spinner;
  mutable std::mutex mutex;
  std::condition_variable changed;
  std::vector<DiagnosticRecord> records;
};

DiagnosticsListener::DiagnosticsListener(const std::string& topic) : impl_(new Impl) {
  impl_->nh.setCallbackQueue(&impl_->queue);
  impl_->subscriber = impl_->nh.subscribe<diagnostic_msgs::DiagnosticArray>(
      topic, 1000, boost::function<void(const diagnostic_msgs::DiagnosticArray::ConstPtr&)>([this](const auto& m) {
        const double now = wall_now();
        std::lock_guard<std::mutex> lock(impl_->mutex);
        for (const diagnostic_msgs::DiagnosticStatus& s : m->status) {
          DiagnosticRecord r;
          r.wall_s = now;
          r.level = s.level;
          r.message = s.message;
          for (const auto& kv : s.values) r.values[kv.key] = kv.value;
          impl_->records.push_back(std::move(r));
        }
        impl_->changed.notify_all();
      }));
  impl_->spinner = std::make_unique<ros::AsyncSpinner>(1, &impl_->queue);
  impl_->spinner->start();
}

DiagnosticsListener::~DiagnosticsListener() {
  impl_->spinner->stop();
  impl_->subscriber.shutdown();
  delete impl_;
}

bool DiagnosticsListener::wait_for(const std::function<bool(const DiagnosticRecord&)>& match, double timeout_s,
                                   DiagnosticRecord* found) {
  std::unique_lock<std::mutex> lock(impl_->mutex);
  size_t seen = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  for (;;) {
    for (; seen < impl_->records.size(); ++seen) {
      if (match(impl_->records[seen])) {
        if (found) *found = impl_->records[seen];
        return true;
      }
    }
    if (impl_->changed.wait_until(lock, deadline) == std::cv_status::timeout && seen == impl_->records.size()) return false;
  }
}

std::vector<DiagnosticRecord> DiagnosticsListener::records() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->records;
}

HilReport run_hil(const HilOptions& options) {
  const auto say = [&](const std::string& line) {
    if (options.progress) options.progress(line);
  };
  if (!(options.duration_s > 1.0)) throw InputError(fmt::format("--duration {} (expected more than 1 s)", options.duration_s));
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
    throw InputError(fmt::format("--player-lead {} ms (expected in [0, 4] ms, the sample period)", 1e3 * options.player_lead_s));
  }
  sim::Scenario scenario = sim::load_scenario(options.scenario);
  if (options.dataset < 1 || options.dataset > static_cast<int>(scenario.durations_s.size())) {
    throw InputError(fmt::format("{}: dataset {} does not exist", options.scenario, options.dataset));
  }
  scenario.durations_s[options.dataset - 1] = options.duration_s;
  const fusion::FusionOptions fusion_options = fusion::read_fusion_options(scenario.fusion, scenario.source);
  const double D = options.duration_s;

  HilReport report;
  report.scenario = options.scenario;
  report.duration_s = D;
  report.rate_factor = options.rate_factor;
  report.faults = options.faults;
  report.timeout_s = fusion_options.timeout_s;
  report.filter = options.filter;
  report.cpu = options.cpu;
  report.player_lead_s = options.player_lead_s;
  const bool with_imu = fusion::make_filter(options.filter, fusion_options)->uses_imu();  // InputError: unknown filter

  say(fmt::format("hil: simulating {} s of {} (dataset {})", D, scenario.name, options.dataset));
  const sim::SimulatedDataset simulated = sim::simulate(scenario, options.dataset);
  std::vector<PoseSample> stream = simulated.measured.pose_stream();
  const std::uint64_t seed = simulated.seed;
  const double a0 = 0.4 * D, a1 = 0.5 * D, b0 = 0.7 * D, b1 = 0.7 * D + 0.3;
  if (options.outage) {
    report.injected["outage_controller_2"] = sim::inject_dropout(stream, 2, a0, a1);
    report.injected["outage_both"] = sim::inject_dropout(stream, 0, b0, b1);
  }
  bool dataset_like = true;  // the played stream is still a dataset (only removals and jumps)
  for (const std::string& spec : options.faults) {
    const auto [kind, count] = inject(stream, spec, seed);
    report.injected[kind] += count;
    if (kind != "dropout" && kind != "jump") dataset_like = false;
  }
  const std::vector<ImageStamp>& images = simulated.measured.images;
  // An IMU-aided filter gets the controllers' IMU streams, as a libsurvive driver
  // publishes them (one sensor_msgs/Imu topic per controller).
  std::vector<ImuSample> imu;
  if (with_imu) {
    for (const ImuSample& s : simulated.measured.imu_stream()) {
      if (s.device == 1 || s.device == 2) imu.push_back(s);
    }
    if (imu.empty()) {
      throw InputError(fmt::format("{}: filter {} needs IMU streams, and the scenario has no `imu:` devices 1 or 2",
                                   options.scenario, options.filter));
    }
  }
  std::set<int> imu_devices;
  for (const ImuSample& s : imu) imu_devices.insert(s.device);

  // The node under test and its inputs.
  const std::filesystem::path out = options.out_dir, node_out = out / "node";
  std::filesystem::create_directories(out);
  std::filesystem::remove_all(node_out);
  CalibrationFile calibration;
  calibration.T_H1_C = simulated.T_H1_C;
  calibration.T_H2_C = simulated.T_H2_C;
  calibration.method = "truth of the simulation (hil)";
  io::write_calibration(out / "handeye.yaml", calibration);
  YAML::Emitter config;
  config << YAML::BeginMap << YAML::Key << "input" << YAML::Value << "tf" << YAML::Key << "world_frame" << YAML::Value
         << "world" << YAML::Key << "controller_frames" << YAML::Value << YAML::Flow << YAML::BeginSeq << "controller_1"
         << "controller_2" << YAML::EndSeq << YAML::Key << "camera_topic" << YAML::Value << "/camera/camera_info"
         << YAML::Key << "camera_type" << YAML::Value << "camera_info" << YAML::Key << "calibration" << YAML::Value
         << (out / "handeye.yaml").string() << YAML::Key << "filter" << YAML::Value << options.filter << YAML::Key
         << "output_topic" << YAML::Value << "/camstick/camera_pose" << YAML::Key << "out_dir" << YAML::Value
         << node_out.string() << YAML::Key << "write_period_s" << YAML::Value << 5.0;
  if (!imu_devices.empty()) {
    config << YAML::Key << "imu_topics" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (int d = 1; d <= 2; ++d) config << (imu_devices.count(d) ? fmt::format("/controller_{}/imu", d) : std::string());
    config << YAML::EndSeq;
    config << YAML::Key << "merge_max_wait_s" << YAML::Value << options.merge_max_wait_s;
    report.merge_max_wait_s = options.merge_max_wait_s;
  }
  if (scenario.fusion && scenario.fusion.IsMap()) config << YAML::Key << "fusion" << YAML::Value << scenario.fusion;
  config << YAML::EndMap;
  io::write_file_atomically(out / "node.yaml", std::string(config.c_str()) + "\n");

  std::unique_ptr<RosMasterProcess> master;
  std::map<std::string, std::string> environment;
  std::string uri = options.master_uri;
  if (uri.empty()) {
    say("hil: starting roscore");
    master = std::make_unique<RosMasterProcess>();
    uri = master->uri();
    environment = master->environment();
  } else {
    environment = {{"ROS_MASTER_URI", uri}, {"ROS_HOSTNAME", "localhost"}};
  }
  // --cpu: the player's thread, the threads it starts (roscpp's, when this run is the
  // process's first ROS client, and the recorder's) and the node it spawns share the CPU.
  // The calling thread's affinity is restored when the run ends (the caller may be a test
  // process); roscpp's threads keep theirs for the process's life.
  struct PinnedThread {
    cpu_set_t previous_cpus;
    bool pinned = false;
    explicit PinnedThread(int cpu) {
      if (cpu < 0) return;
      if (sched_getaffinity(0, sizeof previous_cpus, &previous_cpus) != 0) {
        throw std::runtime_error(fmt::format("hil: reading the CPU affinity failed: {}", std::strerror(errno)));
      }
      cpu_set_t one;
      CPU_ZERO(&one);
      CPU_SET(cpu, &one);
      if (sched_setaffinity(0, sizeof one, &one) != 0) {
        throw std::runtime_error(fmt::format("hil: pinning to CPU {} failed: {}", cpu, std::strerror(errno)));
      }
      pinned = true;
    }
    ~PinnedThread() {
      if (pinned) sched_setaffinity(0, sizeof previous_cpus, &previous_cpus);
    }
  } pinned_player(options.cpu);
  start_ros_client(uri);
  ros::NodeHandle nh;
  ros::CallbackQueue record_queue;
  ros::NodeHandle record_nh;
  record_nh.setCallbackQueue(&record_queue);
  std::vector<Recorded> recorded;
  recorded.reserve(stream.size() + 16);
  std::mutex record_mutex;
  ros::Subscriber pose_sub = record_nh.subscribe<geometry_msgs::PoseWithCovarianceStamped>(
      "/camstick/camera_pose", 100000,
      boost::function<void(const geometry_msgs::PoseWithCovarianceStamped::ConstPtr&)>([&](const auto& m) {
        const double now = wall_now();
        std::lock_guard<std::mutex> lock(record_mutex);
        recorded.push_back({now, to_ns(m->header.stamp), pose_from_msg(m->pose.pose)});
      }),
      ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay());
  ros::AsyncSpinner record_spinner(1, &record_queue);
  record_spinner.start();
  DiagnosticsListener diagnostics;
  ros::Publisher tf_pub = nh.advertise<tf2_msgs::TFMessage>("/tf", 10000);
  ros::Publisher camera_pub = nh.advertise<sensor_msgs::CameraInfo>("/camera/camera_info", 1000);
  std::map<int, ros::Publisher> imu_pubs;
  for (const int d : imu_devices) imu_pubs[d] = nh.advertise<sensor_msgs::Imu>(fmt::format("/controller_{}/imu", d), 10000);
  const auto imu_connected = [&] {
    for (const auto& [d, pub] : imu_pubs) {
      if (pub.getNumSubscribers() < 1) return false;
    }
    return true;
  };

  const std::string binary = options.node_binary.empty() ? own_executable() : options.node_binary;
  say("hil: starting the node under test: " + binary + " node");
  const pid_t node = spawn_process({binary, "node", "--config", (out / "node.yaml").string(), "__name:=camstick_hil_node"},
                                   environment, out / "node.stdout", out / "node.stderr");
  struct NodeGuard {
    pid_t pid;
    bool running = true;
    ~NodeGuard() {
      if (running) stop_process(pid, 5.0);
    }
  } guard{node};
  const double up_deadline = wall_now() + 30.0;
  while (tf_pub.getNumSubscribers() < 1 || camera_pub.getNumSubscribers() < 1 || pose_sub.getNumPublishers() < 1 ||
         !imu_connected()) {
    if (wait_process(node, 0.0) != -1) {
      guard.running = false;
      throw std::runtime_error("the node under test exited before it connected: " + read_text(out / "node.stderr"));
    }
    if (wall_now() > up_deadline) throw std::runtime_error("the node under test did not connect within 30 s");
    system::throw_if_interrupted();
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }

  // Play: stamps origin + t (the whole second after the node connected), published at
  // wall time origin + t / rate_factor, as a driver stamps what it acquires.
  enum class Kind { kSample, kImage, kImu };
  struct Event {
    double t_s;
    Kind kind;
    size_t index;
  };
  // Arrival order is the stream's order (reordered faults stay reordered); each image
  // goes in before the first sample stamped after it, each IMU sample before the first
  // sample stamped at or after it (as offline). (A merge, not a sort: samples must keep
  // their order whatever their stamps.)
  std::vector<Event> events;
  events.reserve(stream.size() + images.size() + imu.size());
  size_t next_image = 0, next_imu = 0;
  for (size_t k = 0; k < stream.size(); ++k) {
    // Between two samples, the images and IMU samples in time order (an IMU sample before
    // an image of its stamp, as offline answers the image after it).
    for (;;) {
      const bool imu_due = next_imu < imu.size() && imu[next_imu].t_s <= stream[k].t_s;
      const bool image_due = next_image < images.size() && images[next_image].t_s < stream[k].t_s;
      if (imu_due && (!image_due || imu[next_imu].t_s <= images[next_image].t_s)) {
        events.push_back({imu[next_imu].t_s, Kind::kImu, next_imu});
        ++next_imu;
      } else if (image_due) {
        events.push_back({images[next_image].t_s, Kind::kImage, next_image});
        ++next_image;
      } else {
        break;
      }
    }
    events.push_back({stream[k].t_s, Kind::kSample, k});
  }
  for (; next_imu < imu.size(); ++next_imu) events.push_back({imu[next_imu].t_s, Kind::kImu, next_imu});
  for (; next_image < images.size(); ++next_image) events.push_back({images[next_image].t_s, Kind::kImage, next_image});
  const std::int64_t origin_s = static_cast<std::int64_t>(std::ceil(wall_now() + 0.3));
  const std::int64_t origin_ns = origin_s * 1000000000LL;
  std::vector<double> publish_wall(stream.size(), 0.0);
  std::map<std::int64_t, std::vector<size_t>> samples_at_stamp;
  double t_max = 0;
  for (const Event& e : events) t_max = std::max(t_max, std::isfinite(e.t_s) ? e.t_s : 0.0);
  say(fmt::format("hil: playing {} samples, {} IMU samples and {} image stamps, {:.0f} s at rate factor {}", stream.size(),
                  imu.size(), images.size(), t_max / options.rate_factor, options.rate_factor));
  double next_progress = wall_now() + 10.0;
  const double play_start = static_cast<double>(origin_s);
  std::vector<double> player_late_s;
  player_late_s.reserve(stream.size());
  double newest_played_t = -std::numeric_limits<double>::infinity();
  // With the latency settings (--cpu, --player-lead) the player's sleeps end to the
  // microsecond instead of after the default 50 us timer slack; set now, after the node
  // was spawned, so that the node runs with the slack it has outside the HIL.
  struct PlayerTimerSlack {
    unsigned long previous = static_cast<unsigned long>(prctl(PR_GET_TIMERSLACK));
    bool set = false;
    explicit PlayerTimerSlack(bool tight) : set(tight) {
      if (set) prctl(PR_SET_TIMERSLACK, 1UL);
    }
    ~PlayerTimerSlack() {
      if (set) prctl(PR_SET_TIMERSLACK, previous);
    }
  } player_slack(options.cpu >= 0 || options.player_lead_s > 0.0);
  for (const Event& e : events) {
    const double t = std::isfinite(e.t_s) ? e.t_s : 0.0;
    sleep_until_wall(play_start + t / options.rate_factor, options.player_lead_s);
    system::throw_if_interrupted();  // Ctrl-C: the guards stop the node and the roscore
    if (e.kind == Kind::kImu) {
      imu_pubs[imu[e.index].device].publish(imu_msg(imu[e.index], origin_ns, fmt::format("controller_{}", imu[e.index].device)));
      ++report.imu_played;
      continue;
    }
    if (e.kind == Kind::kImage) {
      sensor_msgs::CameraInfo info;
      info.header.stamp = stamp_at(images[e.index].t_s, origin_ns);
      info.header.frame_id = "camera";
      camera_pub.publish(info);
      continue;
    }
    const PoseSample& s = stream[e.index];
    tf2_msgs::TFMessage tf;
    tf.transforms.push_back(transform_stamped_msg(s.T_W_H, s.t_s, origin_ns, "world", fmt::format("controller_{}", s.device)));
    if (!s.valid) {
      // A driver that lost tracking says so the vive_ros way: no message. The fusion
      // counts flagged samples; here the flag travels as a NaN translation instead.
      tf.transforms[0].transform.translation.x = std::numeric_limits<double>::quiet_NaN();
    }
    publish_wall[e.index] = wall_now();  // the latency includes the publish call itself
    // The wake-up: the publish after the sample's scheduled time (a reordered sample is
    // late by design and does not count).
    if (!(t < newest_played_t)) player_late_s.push_back(publish_wall[e.index] - (play_start + t / options.rate_factor));
    newest_played_t = std::max(newest_played_t, t);
    tf_pub.publish(tf);
    ++report.played[s.device - 1];
    samples_at_stamp[to_ns(tf.transforms[0].header.stamp)].push_back(e.index);
    if (publish_wall[e.index] >= next_progress) {
      const double done = t / t_max;
      say(fmt::format("hil: {:.0f} % played, {:.0f} s to go", 100.0 * done, (t_max - t) / options.rate_factor));
      next_progress += 10.0;
    }
  }
  report.images_played = static_cast<long>(images.size());
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  say("hil: stopping the node under test");
  const int node_status = stop_process(node, 20.0);
  guard.running = false;
  record_spinner.stop();
  if (node_status != 0) {
    throw std::runtime_error(fmt::format("the node under test exited with {}: {}", node_status, read_text(out / "node.stderr")));
  }

  // What the node counted.
  const YAML::Node summary = YAML::LoadFile((node_out / "node.yaml").string());
  report.node_received[0] = summary["samples"]["controller_1"].as<long>();
  report.node_received[1] = summary["samples"]["controller_2"].as<long>();
  report.dropped = report.played[0] + report.played[1] - report.node_received[0] - report.node_received[1];
  for (const auto& kv : summary["rejected"]) report.node_rejected[kv.first.as<std::string>()] = kv.second.as<long>();
  report.node_out_of_order = report.node_rejected["out_of_order"];
  report.fused_published = summary["estimates"]["published"].as<long>();
  report.fused_recorded = static_cast<long>(recorded.size());
  for (size_t k = 1; k < recorded.size(); ++k) report.fused_reordered += recorded[k].stamp_ns < recorded[k - 1].stamp_ns;
  report.images_answered = summary["images"]["answered"].as<long>();
  report.images_valid = summary["images"]["valid"].as<long>();
  report.node_imu_received = summary["imu"]["received"].as<long>();
  report.node_imu_not_used = summary["imu"]["not_used"].as<long>();
  report.node_merge_timed_out = summary["merge_timed_out"].as<long>();
  report.node_merge_misordered = summary["merge_misordered"].as<long>();
  report.node_cpus = summary["cpus"].as<std::vector<int>>();

  // The offline fusion on exactly the played samples (stamps through the ns, as the node reads them).
  std::vector<PoseSample> played = stream;
  for (PoseSample& s : played) {
    if (std::isfinite(s.t_s)) s.t_s = static_cast<double>(std::llround(s.t_s * 1e9)) * 1e-9;
    if (!s.valid) s.T_W_H.translation().x() = std::numeric_limits<double>::quiet_NaN(), s.valid = true;
  }
  std::vector<ImageStamp> played_images = images;
  for (ImageStamp& i : played_images) i.t_s = static_cast<double>(std::llround(i.t_s * 1e9)) * 1e-9;
  std::vector<ImuSample> played_imu = imu;
  for (ImuSample& i : played_imu) i.t_s = static_cast<double>(std::llround(i.t_s * 1e9)) * 1e-9;
  std::vector<fusion::CameraEstimate> offline_tracking, offline_images;
  if (dataset_like) {
    Dataset d;
    for (const PoseSample& s : played) (s.device == 1 ? d.controller_1 : d.controller_2).push_back({s.t_s, s.T_W_H});
    d.images = played_images;
    for (const ImuSample& i : played_imu) d.imu[i.device].push_back(i);
    const fusion::DatasetFusion f = fusion::fuse_dataset(d, calibration, fusion_options, options.filter, false);
    offline_tracking = f.at_tracking;
    offline_images = f.at_images;
    report.offline_call = "fuse_dataset (camstick fuse)";
  } else {
    std::vector<double> image_stamps_s;
    for (const ImageStamp& i : played_images) image_stamps_s.push_back(i.t_s);
    const fusion::DatasetFusion f = fusion::fuse_at_tracking_and_images(
        played, played_imu, image_stamps_s, calibration.T_H1_C, calibration.T_H2_C, fusion_options, options.filter,
        false);
    offline_tracking = f.at_tracking;
    offline_images = f.at_images;
    report.offline_call = "fuse (the stream call of camstick fuse)";
  }

  // Equality, stamp by stamp: the last fused message of each stamp (what `fuse` answers
  // there) and the node's camera.tum.
  std::map<std::int64_t, Pose> live, from_file;
  for (const Recorded& r : recorded) live[r.stamp_ns] = r.T_W_C;
  for (const StampedPose& p : io::read_tum(node_out / "camera.tum")) from_file[origin_ns + std::llround(p.t_s * 1e9)] = p.pose;
  const auto compare = [&](const std::map<std::int64_t, Pose>& got) {
    for (const fusion::CameraEstimate& e : offline_tracking) {
      const std::int64_t ns = origin_ns + std::llround(e.t_s * 1e9);
      const auto it = got.find(ns);
      if ((it != got.end()) != e.valid) {
        ++report.equality_mismatched_validity;
        continue;
      }
      if (it == got.end()) continue;
      const PoseError err = pose_error(e.T_W_C, it->second);
      report.equality_max_translation_m = std::max(report.equality_max_translation_m, err.translation_m);
      report.equality_max_rotation_rad = std::max(report.equality_max_rotation_rad, err.rotation_rad);
      ++report.equality_compared;
    }
  };
  compare(live);
  compare(from_file);
  const auto csv = node_out / "groundtruth_per_image.csv";
  const std::vector<fusion::GroundTruthRow> rows = fusion::parse_groundtruth_csv(read_text(csv), csv.string());
  double sum_t = 0, sum_r = 0;
  long n_truth = 0;
  for (size_t k = 0; k < rows.size() && k < offline_images.size(); ++k) {
    if (rows[k].valid != offline_images[k].valid) {
      ++report.equality_images_mismatched_validity;
      continue;
    }
    if (!rows[k].valid) continue;
    const PoseError err = pose_error(offline_images[k].T_W_C, rows[k].T_W_C);
    report.equality_images_max_translation_m = std::max(report.equality_images_max_translation_m, err.translation_m);
    report.equality_images_max_rotation_rad = std::max(report.equality_images_max_rotation_rad, err.rotation_rad);
    ++report.equality_images_compared;
    const PoseError truth = pose_error(simulated.truth_camera_at_images[k].pose, rows[k].T_W_C);
    sum_t += truth.translation_m;
    sum_r += truth.rotation_rad;
    report.truth_max_translation_mm = std::max(report.truth_max_translation_mm, 1e3 * truth.translation_m);
    report.truth_max_rotation_deg = std::max(report.truth_max_rotation_deg, truth.rotation_rad * 180.0 / M_PI);
    ++n_truth;
  }
  if (rows.size() != offline_images.size()) {
    report.equality_images_mismatched_validity += static_cast<long>(std::max(rows.size(), offline_images.size()) -
                                                                    std::min(rows.size(), offline_images.size()));
  }
  if (n_truth > 0) {
    report.truth_mean_translation_mm = 1e3 * sum_t / n_truth;
    report.truth_mean_rotation_deg = sum_r / n_truth * 180.0 / M_PI;
  }

  // Latency: input published -> fused message received, the k-th message of a stamp
  // against the k-th sample played at that stamp.
  std::vector<double> latencies;
  std::string latency_csv = "stamp_ns,publish_wall_s,receive_wall_s,latency_ms\n";
  std::map<std::int64_t, size_t> seen_at_stamp;
  for (const Recorded& r : recorded) {
    const auto it = samples_at_stamp.find(r.stamp_ns);
    if (it == samples_at_stamp.end()) continue;
    const size_t k = std::min(seen_at_stamp[r.stamp_ns]++, it->second.size() - 1);
    const double published = publish_wall[it->second[k]];
    latencies.push_back(r.receive_wall_s - published);
    latency_csv += fmt::format("{},{:.6f},{:.6f},{:.4f}\n", r.stamp_ns, published, r.receive_wall_s,
                               1e3 * (r.receive_wall_s - published));
  }
  report.latency = summarize(latencies);
  io::write_file_atomically(out / "latency.csv", latency_csv);
  const std::vector<DiagnosticRecord> diag = diagnostics.records();
  // The node's own measure over the whole run (node.yaml): message stamp -> fused publish.
  report.node_latency.count = summary["latency_ms"]["count"].as<long>();
  report.node_latency.p50_ms = summary["latency_ms"]["p50"].as<double>();
  report.node_latency.p99_ms = summary["latency_ms"]["p99"].as<double>();
  report.node_latency.max_ms = summary["latency_ms"]["max"].as<double>();
  report.node_in_node.count = summary["in_node_ms"]["count"].as<long>();
  report.node_in_node.p50_ms = summary["in_node_ms"]["p50"].as<double>();
  report.node_in_node.p99_ms = summary["in_node_ms"]["p99"].as<double>();
  report.node_in_node.max_ms = summary["in_node_ms"]["max"].as<double>();
  report.player_late = summarize(player_late_s);

  if (options.outage) {
    std::set<std::int64_t> stamps_in_a;
    for (const PoseSample& s : stream) {
      if (s.t_s >= a0 && s.t_s < a1) stamps_in_a.insert(origin_ns + std::llround(s.t_s * 1e9));
    }
    report.one_controller_window_expected = static_cast<long>(stamps_in_a.size());
    for (const auto& [ns, pose] : live) report.one_controller_window_published += stamps_in_a.count(ns);
    double last_before = -1, first_after = -1;
    double t_first_after = 0;
    for (size_t k = 0; k < stream.size(); ++k) {
      if (stream[k].t_s < b0) last_before = std::max(last_before, publish_wall[k]);
      if (stream[k].t_s >= b1 && first_after < 0) first_after = publish_wall[k], t_first_after = stream[k].t_s;
    }
    for (const DiagnosticRecord& r : diag) {
      if (r.wall_s > last_before && r.values.count("valid") && r.values.at("valid") == "false") {
        report.invalid_after_s = r.wall_s - last_before;
        break;
      }
    }
    const std::int64_t back_ns = origin_ns + std::llround(t_first_after * 1e9);
    for (const Recorded& r : recorded) {
      if (r.stamp_ns >= back_ns) {
        report.recovery_after_s = r.receive_wall_s - first_after;
        break;
      }
    }
    for (size_t k = 0; k < images.size() && k < rows.size(); ++k) {
      if (images[k].t_s >= b0 + fusion_options.timeout_s && images[k].t_s < b1) {
        ++report.outage_images;
        report.outage_images_invalid += rows[k].valid ? 0 : 1;
      }
    }
  }

  // Verdict.
  const auto fail = [&](const std::string& why) { report.failures.push_back(why); };
  if (report.equality_mismatched_validity > 0 || report.equality_images_mismatched_validity > 0) {
    fail("the node and the offline fusion disagree on which estimates are valid");
  }
  if (report.equality_max_translation_m > 1e-9 || report.equality_max_rotation_rad > 1e-9 ||
      report.equality_images_max_translation_m > 1e-9 || report.equality_images_max_rotation_rad > 1e-9) {
    fail("the node's poses differ from the offline fusion by more than 1e-9");
  }
  if (options.cpu >= 0 && report.node_cpus != std::vector<int>{options.cpu}) {
    fail(fmt::format("the node was to run on CPU {} and may run on CPUs {}", options.cpu, fmt::join(report.node_cpus, ", ")));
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

  if (options.plot && !latencies.empty()) {
    system::SpawnOptions spawn;
    spawn.stderr_file = out / "plot.stderr";
    const system::SpawnResult plotted = system::run_process(
        system::python_interpreter(CAMSTICK_PYTHON),
        {std::string(CAMSTICK_SOURCE_DIR) + "/drivers/hil/plot_latency.py", (out / "latency.csv").string(),
         (out / "latency.png").string(),
         fmt::format("camstick hil {}: {} s at 2 x {} Hz, rate factor {}", scenario.name, D, scenario.rates.tracking_hz,
                     options.rate_factor)},
        spawn);
    const int status = plotted.exited_ok() ? 0 : 1;
    if (status != 0) fail("the latency plot failed: " + read_text(out / "plot.stderr"));
  }
  return report;
}

std::string HilReport::markdown(const std::string& command, const std::string& commit) const {
  std::string faults_text;
  for (const auto& [k, n] : injected) faults_text += fmt::format("{}{}: {}", faults_text.empty() ? "" : ", ", k, n);
  std::string rejected;
  for (const auto& [k, n] : node_rejected) {
    if (n) rejected += fmt::format("{}{}: {}", rejected.empty() ? "" : ", ", k, n);
  }
  std::string out = fmt::format(
      "# camstick hil: {}\n\nCommand: `{}`  \nCommit: {}\n\n"
      "Played {} s of `{}` at rate factor {} onto a real ROS master (tf world -> controller_1/2, one message per "
      "controller and sample; image stamps as CameraInfo; the IMU samples as sensor_msgs/Imu when the filter uses "
      "them) into `camstick node`.\n\n"
      "| quantity | value |\n|---|---|\n"
      "| injected (samples changed) | {} |\n"
      "| filter of the node | {} |\n"
      "| player and node pinned to | {} |\n"
      "| player's sleep before each message | {} |\n"
      "| samples played (controller 1 / 2) | {} / {} |\n"
      "| samples the node received | {} / {} |\n"
      "| IMU samples played / received / not used by the filter | {} / {} / {} |\n"
      "| samples the node's connection merge ({}) released after its wait / out of fuse's order | {} / {} |\n"
      "| dropped | {} |\n"
      "| node rejections | {} |\n"
      "| fused poses published / received / reordered | {} / {} / {} |\n"
      "| images played / answered / valid | {} / {} / {} |\n"
      "| equality with offline ({}): comparisons (live messages and camera.tum, per stamp) | {} |\n"
      "| max difference (m / rad) | {:.3g} / {:.3g} |\n"
      "| validity mismatches (tracking / images) | {} / {} |\n"
      "| images compared, max difference (m / rad) | {}, {:.3g} / {:.3g} |\n"
      "| error against truth at the images, mean / max | {:.3f} / {:.3f} mm, {:.4f} / {:.4f} deg |\n"
      "| latency publish -> fused received: p50 / p99 / max (n) | {:.3f} / {:.3f} / {:.3f} ms ({}) |\n"
      "| latency in the node, message stamp -> fused publish: p50 / p99 / max (n, whole run) | {:.3f} / {:.3f} / {:.3f} ms ({}) |\n"
      "| of it, the player's wake-up: sample published after its scheduled time, p50 / p99 / max | {:.3f} / {:.3f} / {:.3f} ms |\n"
      "| of it, the node's own part: callback -> fused publish, p50 / p99 / max | {:.3f} / {:.3f} / {:.3f} ms |\n",
      verdict_word(), command, commit, duration_s, scenario, rate_factor, faults_text.empty() ? "none" : faults_text,
      filter, cpu >= 0 ? fmt::format("CPU {}", cpu) : std::string("no CPU (the scheduler's choice)"),
      player_lead_s > 0 ? fmt::format("to {:.2f} ms before its time, then an active wait", 1e3 * player_lead_s)
                        : std::string("to its time"),
      played[0], played[1], node_received[0], node_received[1], imu_played, node_imu_received, node_imu_not_used,
      merge_max_wait_s > 0 ? fmt::format("wait {} s", merge_max_wait_s) : std::string("one connection: nothing held"),
      node_merge_timed_out, node_merge_misordered, dropped, rejected.empty() ? "none" : rejected,
      fused_published, fused_recorded, fused_reordered, images_played, images_answered, images_valid, offline_call,
      equality_compared, equality_max_translation_m, equality_max_rotation_rad, equality_mismatched_validity,
      equality_images_mismatched_validity, equality_images_compared, equality_images_max_translation_m,
      equality_images_max_rotation_rad, truth_mean_translation_mm, truth_max_translation_mm, truth_mean_rotation_deg,
      truth_max_rotation_deg, latency.p50_ms, latency.p99_ms, latency.max_ms, latency.count, node_latency.p50_ms,
      node_latency.p99_ms, node_latency.max_ms, node_latency.count, player_late.p50_ms, player_late.p99_ms,
      player_late.max_ms, node_in_node.p50_ms, node_in_node.p99_ms, node_in_node.max_ms);
  if (invalid_after_s >= 0 || recovery_after_s >= 0 || one_controller_window_expected > 0) {
    out += fmt::format(
        "| controller 2 gone: fused poses published / stamps | {} / {} |\n"
        "| both gone: 'invalid' in diagnostics after the last sample (timeout {} s) | {:.3f} s |\n"
        "| both gone: images invalid / images after the timeout | {} / {} |\n"
        "| back: first fused pose after the first sample | {:.3f} ms |\n",
        one_controller_window_published, one_controller_window_expected, timeout_s, invalid_after_s,
        outage_images_invalid, outage_images, 1e3 * recovery_after_s);
  }
  out += "\n";
  for (const std::string& f : failures) out += "- FAILED: " + f + "\n";
  if (failures.empty()) {
    out += one_controller_window_expected > 0
               ? "All checks passed (equality to 1e-9, no drops, outage flagged and recovered).\n"
               : "All checks passed (equality to 1e-9, no drops; no outage in this run).\n";
  }
  return out;
}

std::string HilReport::json(const std::string& command, const std::string& commit) const {
  nlohmann::json j;
  j["command"] = command;
  j["commit"] = commit;
  j["scenario"] = scenario;
  j["duration_s"] = duration_s;
  j["rate_factor"] = rate_factor;
  j["faults"] = faults;
  j["injected"] = injected;
  j["filter"] = filter;
  j["played"] = {played[0], played[1]};
  j["imu"] = {{"played", imu_played}, {"received", node_imu_received}, {"not_used", node_imu_not_used}};
  j["merge_max_wait_s"] = merge_max_wait_s;
  j["cpu"] = cpu;
  j["node_cpus"] = node_cpus;
  j["player_lead_s"] = player_lead_s;
  j["merge_timed_out"] = node_merge_timed_out;
  j["merge_misordered"] = node_merge_misordered;
  j["node_received"] = {node_received[0], node_received[1]};
  j["dropped"] = dropped;
  j["node_rejected"] = node_rejected;
  j["fused"] = {{"published", fused_published}, {"received", fused_recorded}, {"reordered", fused_reordered}};
  j["images"] = {{"played", images_played}, {"answered", images_answered}, {"valid", images_valid}};
  j["equality"] = {{"offline", offline_call},
                   {"compared", equality_compared},
                   {"max_translation_m", equality_max_translation_m},
                   {"max_rotation_rad", equality_max_rotation_rad},
                   {"validity_mismatches", equality_mismatched_validity},
                   {"images_compared", equality_images_compared},
                   {"images_max_translation_m", equality_images_max_translation_m},
                   {"images_max_rotation_rad", equality_images_max_rotation_rad},
                   {"images_validity_mismatches", equality_images_mismatched_validity}};
  j["truth"] = {{"mean_translation_mm", truth_mean_translation_mm}, {"max_translation_mm", truth_max_translation_mm},
                {"mean_rotation_deg", truth_mean_rotation_deg}, {"max_rotation_deg", truth_max_rotation_deg}};
  j["latency_ms"] = {{"p50", latency.p50_ms}, {"p99", latency.p99_ms}, {"max", latency.max_ms}, {"count", latency.count}};
  j["node_latency_ms"] = {{"p50", node_latency.p50_ms}, {"p99", node_latency.p99_ms}, {"max", node_latency.max_ms},
                          {"count", node_latency.count}};
  j["node_in_node_ms"] = {{"p50", node_in_node.p50_ms}, {"p99", node_in_node.p99_ms}, {"max", node_in_node.max_ms},
                          {"count", node_in_node.count}};
  j["player_late_ms"] = {{"p50", player_late.p50_ms}, {"p99", player_late.p99_ms}, {"max", player_late.max_ms},
                         {"count", player_late.count}};
  j["outage"] = {{"one_controller_published", one_controller_window_published},
                 {"one_controller_stamps", one_controller_window_expected},
                 {"invalid_after_s", invalid_after_s},
                 {"recovery_after_s", recovery_after_s},
                 {"images", outage_images},
                 {"images_invalid", outage_images_invalid},
                 {"timeout_s", timeout_s}};
  j["passed"] = passed;
  j["failures"] = failures;
  return j.dump(2) + "\n";
}

}  // namespace camstick::drivers
