#include "experiments/reproduce_timings.h"

#include <fmt/format.h>

#include <fstream>
#include <nlohmann/json.hpp>

namespace camstick::experiments {

ReproduceTimings ReproduceTimings::load(const std::filesystem::path& dir, std::string& problem) {
  ReproduceTimings t;
  const std::filesystem::path file = dir / "timings.json";
  std::ifstream in(file);
  if (!in) return t;
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    t.command = j.at("command").get<std::string>();
    t.commit = j.at("commit").get<std::string>();
    t.jobs = j.at("jobs").get<int>();
    t.wall_s = j.at("wall_s").get<double>();
    for (const auto& [id, e] : j.at("experiments").items()) {
      t.experiments[id] = {e.at("seconds").get<double>(), e.at("command").get<std::string>(),
                           e.at("commit").get<std::string>()};
    }
  } catch (const nlohmann::json::exception& e) {
    problem = fmt::format("{}: not read ({}); the ETA weighs every experiment the same, and a run with --only "
                          "keeps no earlier time", file.string(), e.what());
    return {};
  }
  return t;
}

std::string ReproduceTimings::json() const {
  nlohmann::json j;
  j["command"] = command;
  j["commit"] = commit;
  j["jobs"] = jobs;
  j["wall_s"] = wall_s;
  j["experiments"] = nlohmann::json::object();
  for (const auto& [id, e] : experiments) {
    j["experiments"][id] = {{"seconds", e.seconds}, {"command", e.command}, {"commit", e.commit}};
  }
  return j.dump(2) + "\n";
}

std::string ReproduceTimings::markdown() const {
  std::string out = fmt::format(
      "# camstick reproduce: wall time per experiment\n\n"
      "Written by `{}` at commit `{}`, which took {:.1f} s with {} job{}. Each experiment's time runs from its "
      "start to its end; with more than one job, experiments share the machine, so the times add up to more "
      "than the run's.\n\n| experiment | wall time (s) | measured by |\n|---|---|---|\n",
      command, commit, wall_s, jobs, jobs == 1 ? "" : "s");
  for (const auto& [id, e] : experiments) {
    out += fmt::format("| {} | {:.1f} | {} |\n", id, e.seconds,
                       e.commit == commit && e.command == command ? std::string("this run")
                                                                  : fmt::format("`{}` at `{}`", e.command, e.commit));
  }
  return out;
}

WeightedEta::WeightedEta(const std::vector<std::string>& ids, const ReproduceTimings& previous) {
  double known_sum = 0.0;
  int known = 0;
  for (const std::string& id : ids) {
    const auto it = previous.experiments.find(id);
    if (it != previous.experiments.end() && it->second.seconds > 0.0) {
      weight_[id] = it->second.seconds;
      known_sum += it->second.seconds;
      ++known;
    }
  }
  weighted_ = known > 0;
  const double fallback = known > 0 ? known_sum / known : 1.0;
  for (const std::string& id : ids) {
    if (!weight_.count(id)) weight_[id] = fallback;
    total_ += weight_[id];
  }
}

double WeightedEta::finished(const std::string& id, double elapsed_s) {
  const auto it = weight_.find(id);
  if (it != weight_.end()) done_ += it->second;
  if (done_ <= 0.0) return 0.0;
  return std::max(0.0, elapsed_s * (total_ - done_) / done_);
}

}  // namespace camstick::experiments
