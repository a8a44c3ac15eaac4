#include "drivers/live/live_node_core.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "core/fusion/filter_registry.h"
#include "core/io/tum.h"
#include "drivers/live/process.h"

namespace camstick::drivers {
namespace {

/// The merge's and the in-node latency's clock: steady (a wall-clock step must not hold
/// or release samples).
double steady_now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// The node's input connections, as stamp_order_merge.h numbers them: the pose input
/// (one /tf connection, or one topic per controller), then each IMU topic.
int pose_streams(const NodeConfig& config) { return config.input == NodeConfig::Input::kTf ? 1 : 2; }
/// IMU topics go through the merge only for a filter that uses them (the others only count
/// them, and must not hold poses back for them).
int imu_streams(const NodeConfig& config) {
  return fusion::filter_descriptor(config.filter).uses_imu ? config.imu_topic_count() : 0;
}

/// Percentiles of a window of latencies (s); the window is consumed.
struct LatencyStats {
  double p50 = 0, p99 = 0, max = 0;
};
LatencyStats stats_of(std::vector<double>& window) {
  LatencyStats s;
  if (window.empty()) return s;
  std::sort(window.begin(), window.end());
  const auto at = [&](double q) { return window[std::min(window.size() - 1, static_cast<size_t>(q * window.size()))]; };
  s.p50 = at(0.5);
  s.p99 = at(0.99);
  s.max = window.back();
  return s;
}

std::int64_t stamp_ns_at(double t_s, std::int64_t origin_ns) {
  return origin_ns + static_cast<std::int64_t>(std::llround(t_s * 1e9));
}

}  // namespace

double live_wall_now_s() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

void print_start_notes(const NodeConfig& config, const NodeCalibration& calibration) {
  if (!calibration.problem.empty()) std::fprintf(stderr, "camstick node: %s\n", calibration.problem.c_str());
  if (const std::string warning = fusion::correlated_error_warning(config.filter, config.fusion); !warning.empty()) {
    std::fprintf(stderr, "camstick node: warning: %s\n", warning.c_str());
  }
}

LiveNodeCore::LiveNodeCore(const NodeConfig& config, const NodeCalibration& calibration, std::string command,
                           LiveNodeTransport& transport)
    : config_(config),
      calibration_problem_(calibration.problem),
      command_(std::move(command)),
      transport_(transport),
      fusion_(config, calibration.calibration),
      merge_(pose_streams(config), imu_streams(config), config.merge_max_wait_s) {}

std::int64_t LiveNodeCore::origin_ns(std::int64_t first_stamp_ns) {
  if (!origin_ns_) {
    constexpr std::int64_t kNsPerS = 1000000000;
    const std::int64_t whole_s =
        first_stamp_ns >= 0 ? first_stamp_ns / kNsPerS : -((-first_stamp_ns + kNsPerS - 1) / kNsPerS);
    origin_ns_ = config_.time_origin_s ? *config_.time_origin_s * kNsPerS : whole_s * kNsPerS;
  }
  return *origin_ns_;
}

double LiveNodeCore::seconds_at(std::int64_t stamp_ns) {
  return static_cast<double>(stamp_ns - origin_ns(stamp_ns)) * 1e-9;
}

int LiveNodeCore::pose_stream(int k) const { return config_.input == NodeConfig::Input::kTf ? 0 : k; }

int LiveNodeCore::imu_stream(int k) const {
  if (merge_.streams() == pose_streams(config_) || config_.imu_topics[k].empty()) return -1;
  int stream = pose_streams(config_);
  for (int j = 0; j < k; ++j) stream += config_.imu_topics[j].empty() ? 0 : 1;
  return stream;
}

void LiveNodeCore::note_tf_frame(const std::string& parent, const std::string& child) {
  if (frames_seen_.size() < 64) frames_seen_.insert(parent + "->" + child);
}

void LiveNodeCore::refuse_message(const std::string& reason, long count) { messages_refused_[reason] += count; }

void LiveNodeCore::receive(int stream, const StampOrderMerge::Item& item) {
  if (const auto* sample = std::get_if<PoseSample>(&item)) {
    // Input diagnostics count arrivals, whatever the merge holds.
    last_sample_wall_s_[sample->device - 1] = live_wall_now_s();
    ++window_received_[sample->device - 1];
  }
  if (stream < 0) {  // an IMU topic the filter does not use: counted, not merged
    fusion_.on_imu(std::get<ImuSample>(item));
    return;
  }
  const double now = steady_now_s();
  merge_.push(stream, item, now);
  process(merge_.release(now));
}

void LiveNodeCore::process(const std::vector<StampOrderMerge::Released>& items) {
  for (const StampOrderMerge::Released& released : items) {
    if (const auto* sample = std::get_if<PoseSample>(&released.item)) on_sample(*sample, released.arrival_s);
    else fusion_.on_imu(std::get<ImuSample>(released.item));
  }
}

void LiveNodeCore::on_sample(const PoseSample& sample, double arrival_steady_s) {
  const std::optional<fusion::CameraEstimate> estimate = fusion_.on_sample(sample);
  if (!estimate || !estimate->valid) return;
  const std::int64_t pose_ns = stamp_ns_at(estimate->t_s, *origin_ns_);
  transport_.publish_pose(*estimate, pose_ns);
  const std::int64_t ns = stamp_ns_at(sample.t_s, *origin_ns_);
  if (config_.publish_tf && ns > last_tf_ns_) {
    // tf refuses a second transform at the same stamp; the first answer of a stamp goes out.
    transport_.publish_tf(*estimate, stamp_ns_at(estimate->t_s, *origin_ns_));
    last_tf_ns_ = ns;
  }
  ++published_;
  // End-to-end latency: the driver stamps its messages with the wall clock at acquisition.
  // Of it, the node's own part: from the message's arrival in the node (its callback) to
  // the publish, the merge's hold included.
  const double latency_s = live_wall_now_s() - static_cast<double>(ns) * 1e-9;
  latency_window_s_.push_back(latency_s);
  latency_run_.add(latency_s);
  in_node_run_.add(steady_now_s() - arrival_steady_s);
}

void LiveNodeCore::on_image(std::int64_t stamp_ns) { fusion_.on_image(seconds_at(stamp_ns)); }

std::string LiveNodeCore::input_name(int k) const {
  return config_.input == NodeConfig::Input::kTf
             ? fmt::format("tf {} -> {}", config_.world_frame, config_.controller_frames[k])
             : fmt::format("topic {}", config_.controller_topics[k]);
}

void LiveNodeCore::check_inputs(double now_wall_s) {
  for (int k = 0; k < 2; ++k) {
    const double since = now_wall_s - (last_sample_wall_s_[k] < 0 ? start_wall_s_ : last_sample_wall_s_[k]);
    if (since > config_.input_wait_s && !reported_missing_[k]) {
      reported_missing_[k] = true;
      std::string seen;
      for (const std::string& f : frames_seen_) seen += (seen.empty() ? "" : ", ") + f;
      std::fprintf(stderr, "camstick node: no %s for %.1f s (controller %d)%s\n", input_name(k).c_str(), since, k + 1,
                   config_.input == NodeConfig::Input::kTf
                       ? (" ; tf frames seen: " + (seen.empty() ? std::string("none") : seen)).c_str()
                       : "");
    } else if (since <= config_.input_wait_s && reported_missing_[k]) {
      reported_missing_[k] = false;
      std::fprintf(stderr, "camstick node: controller %d is back\n", k + 1);
    }
  }
}

void LiveNodeCore::publish_diagnostics(bool stale) {
  DiagnosticReport status;
  status.name = "camstick: fused camera pose";
  status.hardware_id = config_.camera_frame;
  const double now = live_wall_now_s();
  const double window = std::max(1e-9, now - window_start_wall_s_);
  std::string missing;
  for (int k = 0; k < 2; ++k) {
    if (reported_missing_[k]) {
      missing += fmt::format("{}no input for controller {} ({})", missing.empty() ? "" : "; ", k + 1,
                             config_.input == NodeConfig::Input::kTf
                                 ? config_.world_frame + " -> " + config_.controller_frames[k]
                                 : config_.controller_topics[k]);
    }
  }
  if (!fusion_.fusing()) {
    status.level = DiagnosticReport::kError;
    status.message = calibration_problem_;
  } else if (reported_missing_[0] && reported_missing_[1]) {
    status.level = DiagnosticReport::kError;
    status.message = missing;
  } else if (stale) {
    status.level = DiagnosticReport::kError;
    status.message = fmt::format("camera pose invalid: no controller sample for more than {} s (fusion.timeout_s)",
                                 config_.fusion.timeout_s);
  } else if (!missing.empty()) {
    status.level = DiagnosticReport::kWarn;
    status.message = missing;
  } else {
    status.level = DiagnosticReport::kOk;
    status.message = std::string("camera pose ") + fusion_.last_status();
  }
  const auto add = [&](const std::string& key, const std::string& value) { status.values.emplace_back(key, value); };
  const fusion::FusionCounters& c = fusion_.counters();
  add("valid",
      stale || !fusion_.fusing() ? "false" : (std::string(fusion_.last_status()) == "valid" ? "true" : "false"));
  add("status", stale ? "timed_out" : fusion_.last_status());
  for (int k = 0; k < 2; ++k) {
    add(fmt::format("controller_{}_rate_hz", k + 1), fmt::format("{:.1f}", window_received_[k] / window));
    add(fmt::format("controller_{}_received", k + 1), std::to_string(fusion_.samples_received(k + 1)));
  }
  add("samples_accepted", std::to_string(c.accepted));
  add("samples_rejected", std::to_string(c.total_rejected()));
  for (const auto& [reason, n] : c.rejected_by_reason()) add("rejected_" + reason, std::to_string(n));
  for (const auto& [reason, n] : messages_refused_) add("message_refused_" + reason, std::to_string(n));
  add("reinitializations", std::to_string(c.reinitializations));
  add("divergences", std::to_string(c.divergences));
  add("estimates_valid", std::to_string(fusion_.estimates_valid()));
  add("estimates_invalid", std::to_string(fusion_.estimates_invalid()));
  add("published", std::to_string(published_));
  add("images_received", std::to_string(fusion_.images_received()));
  add("imu_received", std::to_string(fusion_.imu_received()));
  add("imu_not_used", std::to_string(fusion_.imu_not_used()));
  add("merge_held", std::to_string(merge_.held()));
  add("merge_timed_out", std::to_string(merge_.timed_out()));
  add("merge_misordered", std::to_string(merge_.misordered()));
  add("images_refused_not_increasing", std::to_string(fusion_.images_refused()));
  add("images_answered", std::to_string(fusion_.images_answered()));
  add("images_valid", std::to_string(fusion_.images_valid()));
  const LatencyStats latency = stats_of(latency_window_s_);
  latency_max_total_s_ = std::max(latency_max_total_s_, latency.max);
  add("latency_p50_ms", fmt::format("{:.3f}", 1e3 * latency.p50));
  add("latency_p99_ms", fmt::format("{:.3f}", 1e3 * latency.p99));
  add("latency_max_ms", fmt::format("{:.3f}", 1e3 * latency.max));
  add("latency_max_since_start_ms", fmt::format("{:.3f}", 1e3 * latency_max_total_s_));
  add("time_origin_ns", origin_ns_ ? std::to_string(*origin_ns_) : "none yet");
  latency_window_s_.clear();
  window_received_ = {0, 0};
  window_start_wall_s_ = now;
  transport_.add_diagnostic_values(status);
  transport_.publish_diagnostics(status);
}

NodeSummary LiveNodeCore::summary() const {
  const fusion::FusionCounters& c = fusion_.counters();
  NodeSummary s;
  s.filter = config_.filter;
  s.tracker_error_model = fusion::tracker_error_model(config_.filter, config_.fusion);
  s.calibration = config_.calibration;
  s.fusing = fusion_.fusing();
  s.time_origin_ns = origin_ns_;
  s.cpus = allowed_cpus();
  for (int k = 0; k < 2; ++k) s.samples_received[k] = fusion_.samples_received(k + 1);
  s.accepted = c.accepted;
  s.not_used = c.not_used;
  s.rejected = c.total_rejected();
  s.reinitializations = c.reinitializations;
  s.divergences = c.divergences;
  s.rejected_by_reason = c.rejected_by_reason();
  s.estimates_valid = fusion_.estimates_valid();
  s.estimates_invalid = fusion_.estimates_invalid();
  s.published = published_;
  s.images_received = fusion_.images_received();
  s.images_refused_not_increasing = fusion_.images_refused();
  s.images_answered = fusion_.images_answered();
  s.images_valid = fusion_.images_valid();
  s.imu_received = fusion_.imu_received();
  s.imu_not_used = fusion_.imu_not_used();
  s.merge_timed_out = merge_.timed_out();
  s.merge_misordered = merge_.misordered();
  s.messages_refused = messages_refused_;
  s.latency_max_ms = 1e3 * latency_max_total_s_;
  s.latency = latency_run_.summary();
  s.in_node = in_node_run_.summary();
  return s;
}

void LiveNodeCore::hand_over() {
  if (writer_) writer_->hand_over(fusion_.take_tum_lines(), fusion_.take_csv_rows(), summary().to_yaml());
}

void LiveNodeCore::start() {
  if (!config_.out_dir.empty()) {
    writer_ = std::make_unique<OutputWriter>(
        config_.out_dir, command_,
        io::format_tum(
            {}, fmt::format("fused T_W_C ({}), camstick node, calibration {}; t in s since time_origin_ns of node.yaml",
                            config_.filter, config_.calibration)),
        LiveFusion::csv_header(), !config_.camera_topic.empty(), config_.write_period_s);
  }
  start_wall_s_ = window_start_wall_s_ = live_wall_now_s();
  next_diagnostics_s_ = start_wall_s_;
  next_hand_over_s_ = start_wall_s_ + config_.write_period_s;
}

void LiveNodeCore::poll() {
  const double now = live_wall_now_s();
  process(merge_.release(steady_now_s()));  // what waited for a connection that stayed silent
  check_inputs(now);
  // The pose goes stale when the newest sample is older than the timeout: say so at once.
  // (Wall time since the newest sample arrived: stamps need not be on this clock.)
  const double newest_arrival = std::max(last_sample_wall_s_[0], last_sample_wall_s_[1]);
  const bool stale = fusion_.fusing() && newest_arrival >= 0 && now - newest_arrival > config_.fusion.timeout_s;
  if (now >= next_diagnostics_s_ || stale != stale_) {
    stale_ = stale;
    publish_diagnostics(stale);
    next_diagnostics_s_ = now + config_.diagnostics_period_s;
  }
  if (now >= next_hand_over_s_) {
    hand_over();
    next_hand_over_s_ = now + config_.write_period_s;
  }
}

void LiveNodeCore::finish() {
  process(merge_.release_all());
  fusion_.finish();
  hand_over();
  if (writer_) writer_->stop();
}

void LiveNodeCore::publish_final_diagnostics() { publish_diagnostics(stale_); }

}  // namespace camstick::drivers
