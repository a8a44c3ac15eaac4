#include "drivers/live/node_summary.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <utility>
#include <vector>

#include "core/io/yaml_map.h"

namespace camstick::drivers {
namespace {

std::string latency_yaml(const LatencySummary& l) {
  return fmt::format("{{count: {}, p50: {:.3f}, p99: {:.3f}, max: {:.3f}}}", l.count, l.p50_ms, l.p99_ms, l.max_ms);
}

LatencySummary read_latency(io::YamlMap m) {
  LatencySummary l;
  l.count = m.integer("count", 0);
  l.p50_ms = m.number("p50", 0.0);
  l.p99_ms = m.number("p99", 0.0);
  l.max_ms = m.number("max", 0.0);
  m.finish();
  return l;
}

}  // namespace

std::string NodeSummary::to_yaml() const {
  const auto counts = [](const std::map<std::string, long>& by_reason) {
    std::string text;
    for (const auto& [reason, n] : by_reason) text += fmt::format("{}{}: {}", text.empty() ? "" : ", ", reason, n);
    return text;
  };
  return fmt::format(
      "# camstick node summary (rewritten with the outputs)\n"
      "filter: {}\ntracker_error_model: '{}'\ncalibration: '{}'\nfusing: {}\ntime_origin_ns: {}\n"
      "# the CPUs the node may run on\ncpus: [{}]\n"
      "samples: {{controller_1: {}, controller_2: {}, accepted: {}, not_used: {}, rejected: {}, reinitializations: {}, "
      "divergences: {}}}\nrejected: {{{}}}\n"
      "estimates: {{valid: {}, invalid: {}, published: {}}}\n"
      "images: {{received: {}, refused_not_increasing: {}, answered: {}, valid: {}}}\n"
      "imu: {{received: {}, not_used: {}}}\n"
      "# samples the connection merge released after merge_max_wait_s, and after one fuse reads after them\n"
      "merge_timed_out: {}\nmerge_misordered: {}\n"
      "# input messages refused before the fusion, by reason\nmessages_refused: {{{}}}\n"
      "latency_max_ms: {:.3f}\n"
      "# stamp -> publish over the whole run (10 us bins)\n"
      "latency_ms: {}\n"
      "# of it, the node's part: the message's callback -> publish (10 us bins)\n"
      "in_node_ms: {}\n",
      filter, tracker_error_model, calibration, fusing ? "true" : "false",
      time_origin_ns ? std::to_string(*time_origin_ns) : "null", fmt::join(cpus, ", "), samples_received[0],
      samples_received[1], accepted, not_used, rejected, reinitializations, divergences, counts(rejected_by_reason),
      estimates_valid, estimates_invalid, published, images_received, images_refused_not_increasing, images_answered,
      images_valid, imu_received, imu_not_used, merge_timed_out, merge_misordered, counts(messages_refused),
      latency_max_ms, latency_yaml(latency), latency_yaml(in_node));
}

NodeSummary NodeSummary::parse(const std::string& text, const std::string& source) {
  io::YamlMap m = io::YamlMap::parse(text, source);
  NodeSummary s;
  s.filter = m.string("filter");
  s.tracker_error_model = m.string("tracker_error_model");
  s.calibration = m.string("calibration");
  s.fusing = m.boolean("fusing");
  const YAML::Node origin = m.raw("time_origin_ns");
  if (!origin.IsNull()) s.time_origin_ns = m.integer("time_origin_ns");
  for (const double cpu : m.numbers("cpus", -1, 0.0)) s.cpus.push_back(static_cast<int>(cpu));
  // The counts, mapping by mapping: (mapping, key, field).
  using Counts = std::vector<std::pair<const char*, long*>>;
  const std::pair<const char*, Counts> counts[] = {
      {"samples",
       {{"controller_1", &s.samples_received[0]},
        {"controller_2", &s.samples_received[1]},
        {"accepted", &s.accepted},
        {"not_used", &s.not_used},
        {"rejected", &s.rejected},
        {"reinitializations", &s.reinitializations},
        {"divergences", &s.divergences}}},
      {"estimates", {{"valid", &s.estimates_valid}, {"invalid", &s.estimates_invalid}, {"published", &s.published}}},
      {"images",
       {{"received", &s.images_received},
        {"refused_not_increasing", &s.images_refused_not_increasing},
        {"answered", &s.images_answered},
        {"valid", &s.images_valid}}},
      {"imu", {{"received", &s.imu_received}, {"not_used", &s.imu_not_used}}}};
  for (const auto& [name, fields] : counts) {
    io::YamlMap section = m.map(name);
    for (const auto& [key, field] : fields) *field = section.integer(key, 0);
    section.finish();
  }
  io::YamlMap rejected = m.map("rejected");
  for (const auto& entry : rejected.node()) {
    const std::string reason = entry.first.as<std::string>();
    s.rejected_by_reason[reason] = rejected.integer(reason, 0);
  }
  rejected.finish();
  s.merge_timed_out = m.integer("merge_timed_out", 0);
  s.merge_misordered = m.integer("merge_misordered", 0);
  if (m.has("messages_refused")) {
    io::YamlMap refused = m.map("messages_refused");
    for (const auto& entry : refused.node()) {
      const std::string reason = entry.first.as<std::string>();
      s.messages_refused[reason] = refused.integer(reason, 0);
    }
    refused.finish();
  }
  s.latency_max_ms = m.number("latency_max_ms", 0.0);
  s.latency = read_latency(m.map("latency_ms"));
  s.in_node = read_latency(m.map("in_node_ms"));
  m.finish();
  return s;
}

}  // namespace camstick::drivers
