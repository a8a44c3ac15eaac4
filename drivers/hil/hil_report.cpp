// The HIL's report: Markdown for people, JSON for tools (drivers/hil/hil.h HilReport).
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <nlohmann/json.hpp>

#include "core/io/counts_text.h"
#include "drivers/hil/hil.h"

namespace camstick::drivers {

std::string HilReport::markdown(const std::string& command, const std::string& commit) const {
  const std::string faults_text = io::counts_text(injected), rejected = io::counts_text(node_rejected);
  std::string out = fmt::format(
      "# camstick hil: {}\n\nCommand: `{}`  \nCommit: {}\n\n"
      "Played {} s of `{}` at rate factor {} {}.\n\n"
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
      "| latency in the node, message stamp -> fused publish: p50 / p99 / max (n, whole run) | {:.3f} / {:.3f} / "
      "{:.3f} ms ({}) |\n"
      "| of it, the player's wake-up: sample published after its scheduled time, p50 / p99 / max | {:.3f} / {:.3f} / "
      "{:.3f} ms |\n"
      "| of it, the node's own part: callback -> fused publish, p50 / p99 / max | {:.3f} / {:.3f} / {:.3f} ms |\n",
      verdict_word(), command, commit, duration_s, scenario, rate_factor, played_onto, faults_text, filter,
      cpu >= 0 ? fmt::format("CPU {}", cpu) : std::string("no CPU (the scheduler's choice)"),
      player_lead_s > 0 ? fmt::format("to {:.2f} ms before its time, then an active wait", 1e3 * player_lead_s)
                        : std::string("to its time"),
      played[0], played[1], node_received[0], node_received[1], imu_played, node_imu_received, node_imu_not_used,
      merge_max_wait_s > 0 ? fmt::format("wait {} s", merge_max_wait_s) : std::string("one connection: nothing held"),
      node_merge_timed_out, node_merge_misordered, dropped, rejected, fused_published, fused_recorded, fused_reordered,
      images_played, images_answered, images_valid, offline_call, equality_compared, equality_max_translation_m,
      equality_max_rotation_rad, equality_mismatched_validity, equality_images_mismatched_validity,
      equality_images_compared, equality_images_max_translation_m, equality_images_max_rotation_rad,
      truth_mean_translation_mm, truth_max_translation_mm, truth_mean_rotation_deg, truth_max_rotation_deg,
      latency.p50_ms, latency.p99_ms, latency.max_ms, latency.count, node_latency.p50_ms, node_latency.p99_ms,
      node_latency.max_ms, node_latency.count, player_late.p50_ms, player_late.p99_ms, player_late.max_ms,
      node_in_node.p50_ms, node_in_node.p99_ms, node_in_node.max_ms);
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
  j["truth"] = {{"mean_translation_mm", truth_mean_translation_mm},
                {"max_translation_mm", truth_max_translation_mm},
                {"mean_rotation_deg", truth_mean_rotation_deg},
                {"max_rotation_deg", truth_max_rotation_deg}};
  j["latency_ms"] = {
      {"p50", latency.p50_ms}, {"p99", latency.p99_ms}, {"max", latency.max_ms}, {"count", latency.count}};
  j["node_latency_ms"] = {{"p50", node_latency.p50_ms},
                          {"p99", node_latency.p99_ms},
                          {"max", node_latency.max_ms},
                          {"count", node_latency.count}};
  j["node_in_node_ms"] = {{"p50", node_in_node.p50_ms},
                          {"p99", node_in_node.p99_ms},
                          {"max", node_in_node.max_ms},
                          {"count", node_in_node.count}};
  j["player_late_ms"] = {{"p50", player_late.p50_ms},
                         {"p99", player_late.p99_ms},
                         {"max", player_late.max_ms},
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
