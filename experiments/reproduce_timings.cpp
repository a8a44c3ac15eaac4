#include "experiments/reproduce_timings.h"

#include <fmt/format.h>

#include <algorithm>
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

WeightedEta::WeightedEta(const std::vector<std::string>& ids, const ReproduceTimings& previous, int jobs)
    : order_(ids), jobs_(std::max(1, jobs)) {
  double known_sum = 0.0;
  int known = 0;
  for (const std::string& id : ids) {
    const auto it = previous.experiments.find(id);
    if (it != previous.experiments.end() && it->second.seconds > 0.0) {
      expected_s_[id] = it->second.seconds;
      known_sum += it->second.seconds;
      ++known;
    }
  }
  weighted_ = known > 0;
  const double fallback = known > 0 ? known_sum / known : 1.0;
  for (const std::string& id : ids) {
    if (!expected_s_.count(id)) expected_s_[id] = fallback;
  }
}

void WeightedEta::started(const std::string& id, double elapsed_s) { started_s_[id] = elapsed_s; }

double WeightedEta::finished(const std::string& id, double elapsed_s) {
  took_s_[id] = elapsed_s - (started_s_.count(id) ? started_s_[id] : 0.0);
  // How this run compares with the expected times, over what finished.
  double took = 0.0, expected = 0.0;
  for (const auto& [done, seconds] : took_s_) {
    took += seconds;
    expected += expected_s_[done];
  }
  const double pace = expected > 0.0 && took > 0.0 ? took / expected : 1.0;
  // The pool's threads: each running experiment's expected rest, then the waiting ones in order.
  std::vector<double> free_at;
  for (const std::string& e : order_) {
    if (started_s_.count(e) && !took_s_.count(e)) {
      free_at.push_back(std::max(0.0, pace * expected_s_[e] - (elapsed_s - started_s_[e])));
    }
  }
  while (static_cast<int>(free_at.size()) < jobs_) free_at.push_back(0.0);
  for (const std::string& e : order_) {
    if (started_s_.count(e)) continue;
    *std::min_element(free_at.begin(), free_at.end()) += pace * expected_s_[e];
  }
  return *std::max_element(free_at.begin(), free_at.end());
}

}  // namespace camstick::experiments
