#include "experiments/reproduce.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <fstream>
#include <mutex>
#include <set>

#include "core/errors.h"
#include "core/io/atomic_file.h"
#include "core/io/output_set.h"
#include "core/system/interrupt.h"
#include "core/version.h"
#include "experiments/common.h"
#include "experiments/paper_values.h"
#include "experiments/parallel.h"
#include "experiments/reproduce_timings.h"
#include "experiments/run_cache.h"

namespace camstick::experiments {
namespace {

/// One experiment's section of an earlier report, kept when --only reruns others.
struct EarlierSection {
  std::string title, markdown;
  nlohmann::json json, provenance;
};

/// The sections of an earlier paper_sim.md / paper_sim.json in `dir` (none when absent or
/// unreadable): the Markdown is split at the "## ID: TITLE" headings of registered ids.
std::map<std::string, EarlierSection> earlier_sections(const std::filesystem::path& dir) {
  std::map<std::string, EarlierSection> out;
  std::ifstream json_in(dir / "paper_sim.json");
  std::ifstream md_in(dir / "paper_sim.md");
  if (!json_in || !md_in) return out;
  nlohmann::json json;
  try {
    json = nlohmann::json::parse(json_in);
  } catch (const nlohmann::json::exception&) {
    return out;
  }
  const std::string md((std::istreambuf_iterator<char>(md_in)), std::istreambuf_iterator<char>());
  const auto& experiments = registered_experiments();
  std::vector<std::pair<size_t, std::string>> headings;  // offset, id
  for (size_t at = 0; at < md.size();) {
    const size_t line_end = std::min(md.find('\n', at), md.size());
    const std::string line = md.substr(at, line_end - at);
    if (line.rfind("## ", 0) == 0) {
      const size_t colon = line.find(": ");
      if (colon != std::string::npos && experiments.count(line.substr(3, colon - 3))) {
        headings.emplace_back(at, line.substr(3, colon - 3));
      }
    }
    at = line_end + 1;
  }
  for (size_t k = 0; k < headings.size(); ++k) {
    const auto [start, id] = headings[k];
    if (!json.contains(id)) continue;
    const size_t end = k + 1 < headings.size() ? headings[k + 1].first : md.size();
    const std::string block = md.substr(start, end - start);
    const size_t title_end = block.find('\n');
    EarlierSection section;
    section.title = block.substr(3 + id.size() + 2, title_end - (3 + id.size() + 2));
    // The block is "## ID: TITLE\n\nMARKDOWN\n" (see below); recover MARKDOWN exactly.
    section.markdown = block.size() > title_end + 2 ? block.substr(title_end + 2) : "";
    if (!section.markdown.empty() && section.markdown.back() == '\n') section.markdown.pop_back();
    section.json = json[id];
    if (json.contains("sections") && json["sections"].contains(id)) section.provenance = json["sections"][id];
    else
      section.provenance = {{"command", json.value("command", "unknown")}, {"commit", json.value("commit", "unknown")}};
    out[id] = std::move(section);
  }
  return out;
}

/// True when `relative` (a file of the output directory) is a figure or table of
/// experiment `id`: listed in its earlier section, or named after it ("e4_...", "images/v1_...").
bool belongs_to(const std::string& relative, const std::string& id, const nlohmann::json& provenance) {
  if (provenance.contains("files")) {
    for (const auto& f : provenance["files"]) {
      if (f.get<std::string>() == relative) return true;
    }
  }
  std::string prefix;
  for (char c : id) prefix += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  prefix += "_";
  return std::filesystem::path(relative).filename().string().rfind(prefix, 0) == 0;
}

void require_registered(const std::string& option, const std::vector<std::string>& ids) {
  const auto& experiments = registered_experiments();
  for (const std::string& id : ids) {
    if (!experiments.count(id)) {
      std::vector<std::string> known;
      for (const auto& [name, entry] : experiments) known.push_back(name);
      throw InputError(
          fmt::format("{}: unknown experiment '{}' (expected one of: {})", option, id, fmt::join(known, ", ")));
    }
  }
}

}  // namespace

std::set<std::string> all_but(const std::vector<std::string>& skip) {
  require_registered("--skip", skip);
  std::set<std::string> rest;
  for (const auto& [id, entry] : registered_experiments()) {
    if (std::find(skip.begin(), skip.end(), id) == skip.end()) rest.insert(id);
  }
  if (rest.empty()) throw InputError("--skip: leaves no experiment to run");
  return rest;
}

namespace {

/// timings.json and timings.md of this run into `output`: the experiments' wall times
/// (s), the others' from `previous` when --only ran some of them.
void write_timings(const ReproduceOptions& options, const ReproduceTimings& previous,
                   const std::vector<std::string>& ids, const std::vector<double>& seconds, double wall_s,
                   io::OutputSet& output) {
  ReproduceTimings timings;
  timings.command = options.command_line;
  timings.commit = git_commit();
  timings.jobs = pool_jobs(options.jobs);
  timings.wall_s = wall_s;
  for (const auto& [id, t] : previous.experiments) {
    // --only keeps the others'
    if (!options.only.empty() && registered_experiments().count(id)) timings.experiments[id] = t;
  }
  for (size_t i = 0; i < ids.size(); ++i)
    timings.experiments[ids[i]] = {seconds[i], options.command_line, git_commit()};
  output.write("timings.json", timings.json());
  output.write("timings.md", timings.markdown());
}

}  // namespace

ReproduceSummary reproduce(const ReproduceOptions& options) {
  const auto& experiments = registered_experiments();
  require_registered("--only", std::vector<std::string>(options.only.begin(), options.only.end()));
  // The report, its JSON and every figure are one output set (core/io/output_set.h):
  // the experiments write into its temporary directory, and the earlier report stays
  // whole until the new one is complete. results/ is shared by design (sweeps/, ros_live/,
  // baseline.json of regress, reliability.md): the update carries every file it did not
  // write, untouched, and lists it as kept.
  io::OutputRules rules;
  rules.existing = io::ExistingDirectory::update;
  rules.carry_foreign_files = true;
  io::OutputSet output(options.out_dir, options.command_line, rules);
  ReproduceOptions staged = options;
  staged.out_dir = output.staging();
  // The datasets and tables several experiments read, made once for this run.
  staged.cache = std::make_shared<RunCache>();
  const std::map<std::string, EarlierSection> earlier =
      options.only.empty() ? std::map<std::string, EarlierSection>{} : earlier_sections(options.out_dir);
  ReproduceSummary summary;
  std::vector<const ExperimentEntry*> selected;
  for (const auto& [id, entry] : experiments) {
    if (options.only.empty() || options.only.count(id)) selected.push_back(&entry);
  }
  // The experiments run on the pool (--jobs); each fills only its own slot, in id order,
  // so the report is the same bytes as a serial run (tests/experiments/parallel_test.cpp).
  summary.results.resize(selected.size());
  // Progress: each experiment's wall time when it ends, with the count done and an ETA
  // from the experiments' times in the directory's timings.json (the last run's; see
  // WeightedEta), or from equal times when there is none.
  std::string timings_problem;
  const ReproduceTimings previous_timings = ReproduceTimings::load(options.out_dir, timings_problem);
  if (!timings_problem.empty()) progress(options, "reproduce", timings_problem);
  std::vector<std::string> selected_ids;
  for (const ExperimentEntry* entry : selected) selected_ids.push_back(entry->id);
  WeightedEta eta(selected_ids, previous_timings, pool_jobs(options.jobs));
  std::vector<double> experiment_seconds(selected.size(), 0.0);
  const auto started = std::chrono::steady_clock::now();
  std::mutex progress_mutex;
  std::size_t finished = 0;
  const auto seconds_since = [](std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
  };
  const auto clock_text = [](double s) {
    const long total = std::lround(s);
    return fmt::format("{}:{:02d}", total / 60, static_cast<int>(total % 60));
  };
  parallel_for(selected.size(), options.jobs, [&](std::size_t i) {
    const ExperimentEntry& entry = *selected[i];
    system::throw_if_interrupted();
    progress(options, entry.id, entry.title);
    const auto experiment_started = std::chrono::steady_clock::now();
    {
      const std::lock_guard<std::mutex> lock(progress_mutex);
      eta.started(entry.id, seconds_since(started));
    }
    ExperimentResult result = entry.run(staged);
    {
      const std::lock_guard<std::mutex> lock(progress_mutex);
      ++finished;
      const double elapsed = seconds_since(started);
      experiment_seconds[i] = seconds_since(experiment_started);
      progress(
          options, entry.id,
          fmt::format("done in {:.1f} s | {}/{} experiments | elapsed {} | ETA {}", experiment_seconds[i], finished,
                      selected.size(), clock_text(elapsed), clock_text(eta.finished(entry.id, elapsed))));
    }
    result.id = entry.id;
    result.title = entry.title;
    summary.results[i] = std::move(result);
  });

  std::set<std::string> scenario_files;
  for (const auto& r : summary.results) {
    for (const std::string& file : r.scenarios) {
      scenario_files.insert(source_relative_path(file));
      output.add_input(file);
    }
  }
  nlohmann::json json;
  json["commit"] = git_commit();
  json["command"] = options.command_line;
  json["seed"] = options.seed ? nlohmann::json(*options.seed) : nlohmann::json("from each scenario");
  json["scenarios"] = std::vector<std::string>(scenario_files.begin(), scenario_files.end());
  json["version"] = version();
  // The paper's values the report may cite (the number check accepts exactly these).
  json["paper_values"] = paper::values_json();
  std::string markdown = fmt::format(
      "# camstick: the paper's simulated experiments\n\n"
      "Generated by `{}` at commit `{}` (camstick `{}`); seed: {}; scenarios: {}.\n"
      "Paper: Winkel, Nakath, Woelk, Köser, \"Design, Implementation, and Evaluation of an "
      "External Pose-Tracking System for Underwater Cameras\", PFG {}. Every table puts our "
      "value beside the paper's and says why they differ.\n\n",
      options.command_line, git_commit(), version(),
      options.seed ? std::to_string(*options.seed) : "from each scenario", fmt::join(scenario_files, ", "),
      paper::kPublicationYear);
  // --only: the sections of the other experiments come from the earlier report, in id
  // order, each with the command and commit that made it.
  std::map<std::string, const ExperimentResult*> fresh;
  for (const auto& r : summary.results) fresh[r.id] = &r;
  std::vector<std::string> kept;
  for (const auto& [id, section] : earlier) {
    if (!fresh.count(id))
      kept.push_back(fmt::format("{} (`{}` at `{}`)", id, section.provenance.value("command", "?"),
                                 section.provenance.value("commit", "?")));
  }
  if (!kept.empty()) {
    markdown += fmt::format("Sections kept from earlier runs (this run made only {}): {}.\n\n",
                            fmt::join(options.only, ", "), fmt::join(kept, "; "));
  }
  for (const auto& [id, entry] : experiments) {
    if (fresh.count(id)) {
      const ExperimentResult& r = *fresh[id];
      json[r.id] = r.json;
      std::vector<std::string> files = r.figures;
      for (const std::string& png : r.figures) {
        files.push_back(std::filesystem::path(png).replace_extension(".csv").string());
      }
      json["sections"][r.id] = {{"command", options.command_line}, {"commit", git_commit()}, {"files", files}};
      markdown += fmt::format("## {}: {}\n\n{}\n", r.id, r.title, r.markdown);
    } else if (earlier.count(id)) {
      const EarlierSection& section = earlier.at(id);
      json[id] = section.json;
      json["sections"][id] = section.provenance;
      markdown += fmt::format("## {}: {}\n\n{}\n", id, section.title, section.markdown);
    }
  }
  output.write("paper_sim.md", markdown);
  output.write("paper_sim.json", json.dump(2) + "\n");
  // The times (not in paper_sim.*: those are a function of scenario, seed and code).
  write_timings(options, previous_timings, selected_ids, experiment_seconds, seconds_since(started), output);
  // Figures of the rerun experiments are replaced (a stale one is dropped); every other
  // file of the directory stays.
  output.keep_existing([&](const std::string& relative) {
    for (const auto& [id, r] : fresh) {
      const nlohmann::json provenance = earlier.count(id) ? earlier.at(id).provenance : nlohmann::json::object();
      if (belongs_to(relative, id, provenance)) return false;
    }
    return true;
  });
  for (const auto& [id, r] : fresh) output.note("experiment " + id, r->title);
  output.commit();
  summary.markdown_path = options.out_dir / "paper_sim.md";
  summary.json_path = options.out_dir / "paper_sim.json";
  return summary;
}

}  // namespace camstick::experiments
