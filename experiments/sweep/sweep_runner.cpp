#include "experiments/sweep/sweep_runner.h"

#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <nlohmann/json.hpp>
#include <regex>

#include "core/errors.h"
#include "core/io/atomic_file.h"
#include "core/system/interrupt.h"
#include "core/version.h"
#include "experiments/parallel.h"
#include "experiments/sweep/sweep_pipeline.h"
#include "experiments/sweep/sweep_report.h"

namespace camstick::experiments::sweep {
namespace {

using Json = nlohmann::ordered_json;

std::string fingerprint(const SweepDefinition& sweep, const SweepPoint& point) {
  // FNV-1a 64 over everything a point's result depends on.
  std::string text = sweep.text + '\0' + io::read_file(sweep.scenario) + '\0' + git_commit();
  for (const config::Override& o : point.overrides) text += '\0' + o.key + '=' + o.value;
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const unsigned char c : text) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return fmt::format("{:016x}", h);
}

Json value_json(const Axis& axis, const std::string& text) {
  if (axis.numeric) return Json(std::stod(text));
  return Json(text);
}

Json metric_json(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

Json point_document(const SweepDefinition& sweep, const SweepPoint& point, const std::string& print) {
  Json doc;
  doc["sweep"] = sweep.name;
  doc["fingerprint"] = print;
  doc["index"] = point.index;
  Json values = Json::object();
  for (size_t a = 0; a < sweep.axes.size(); ++a)
    values[sweep.axes[a].name] = value_json(sweep.axes[a], point.values[a]);
  doc["values"] = values;
  Json runs = Json::array();
  for (int s = 0; s < sweep.seeds; ++s) {
    const std::uint64_t seed = run_seed(sweep, point.index, s);
    const RunOutcome outcome = run_point(sweep, point, seed);
    Json metrics = Json::object();
    for (const std::string& name : sweep.metrics) metrics[name] = metric_json(find_metric(name)->value(outcome));
    runs.push_back({{"seed_index", s}, {"seed", seed}, {"metrics", metrics}});
  }
  doc["runs"] = runs;
  return doc;
}

std::filesystem::path point_path(const std::filesystem::path& out, std::size_t index) {
  return out / "points" / fmt::format("point_{:06d}.json", index);
}

/// The finished point file, when it exists and its fingerprint is current.
std::optional<Json> finished_point(const std::filesystem::path& path, const std::string& print) {
  if (!std::filesystem::exists(path)) return std::nullopt;
  try {
    Json doc = Json::parse(io::read_file(path));
    if (doc.value("fingerprint", "") == print) return doc;
  } catch (const std::exception&) {
    // A foreign or damaged file is not a finished point: it is computed again.
  }
  return std::nullopt;
}

std::string clock_text(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "--:--";
  const long s = std::lround(seconds);
  return s >= 3600 ? fmt::format("{}:{:02d}:{:02d}", s / 3600, s / 60 % 60, s % 60)
                   : fmt::format("{}:{:02d}", s / 60, s % 60);
}

class ProgressBar {
 public:
  ProgressBar(bool enabled, std::string name, std::size_t total, std::size_t resumed, const MpiRanks& ranks)
      : enabled_(enabled),
        name_(std::move(name)),
        total_(total),
        done_(resumed),
        resumed_(resumed),
        tty_(isatty(2) == 1),
        rank_(ranks.size() > 1 ? fmt::format(" rank {}/{}", ranks.rank(), ranks.size()) : ""),
        start_(std::chrono::steady_clock::now()) {
    print();
  }
  void point_done() {
    std::lock_guard<std::mutex> lock(mutex_);
    ++done_;
    print();
  }
  void finish() {
    if (enabled_ && tty_) std::fputc('\n', stderr);
  }

 private:
  void print() {
    if (!enabled_) return;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const std::size_t computed = done_ - resumed_;
    const double eta =
        computed > 0 ? elapsed / static_cast<double>(computed) * static_cast<double>(total_ - done_) : NAN;
    const int width = 30;
    const int filled = total_ ? static_cast<int>(width * done_ / total_) : width;
    const std::string bar =
        std::string(static_cast<size_t>(filled), '#') + std::string(static_cast<size_t>(width - filled), '.');
    std::fprintf(stderr, "%s[sweep %s%s] [%s] %zu/%zu points (%zu resumed) | elapsed %s | ETA %s%s", tty_ ? "\r" : "",
                 name_.c_str(), rank_.c_str(), bar.c_str(), done_, total_, resumed_, clock_text(elapsed).c_str(),
                 done_ == total_ ? "0:00" : clock_text(eta).c_str(), tty_ ? "" : "\n");
    std::fflush(stderr);
  }
  bool enabled_;
  std::string name_;
  std::size_t total_, done_, resumed_;
  bool tty_;
  std::string rank_;
  std::chrono::steady_clock::time_point start_;
  std::mutex mutex_;
};

int default_jobs(int jobs, const MpiRanks& ranks) {
  if (jobs > 0) return jobs;
  // Ranks on one node share its cores (Open MPI tells each rank how many are local).
  int local = 1;
  if (const char* s = std::getenv("OMPI_COMM_WORLD_LOCAL_SIZE")) local = std::max(1, std::atoi(s));
  return std::max(1, pool_jobs(0) / (ranks.launched_by_mpirun() ? local : 1));
}

}  // namespace

io::OutputRules sweep_output_rules(const SweepDefinition& sweep) {
  io::OutputRules rules;
  rules.existing = io::ExistingDirectory::update;
  rules.inputs = {sweep.file, sweep.scenario};
  rules.also_own = [](const std::string& relative) {
    static const std::regex point_file(R"(points/point_[0-9]{6}\.json(\.tmp\.[0-9]+)?)");
    return std::regex_match(relative, point_file);
  };
  return rules;
}

SweepRunSummary run_sweep(const SweepDefinition& sweep, const SweepOptions& options, const MpiRanks& ranks) {
  io::check_output_directory(options.out_dir, io::output_set_kind(options.command_line), sweep_output_rules(sweep));
  const std::vector<SweepPoint> points = make_points(sweep);
  SweepRunSummary summary;
  summary.points = points.size();

  // This rank's points; finished ones are read back when resuming.
  std::vector<std::size_t> mine;
  for (std::size_t i = static_cast<std::size_t>(ranks.rank()); i < points.size();
       i += static_cast<std::size_t>(ranks.size())) {
    mine.push_back(i);
  }
  std::vector<std::optional<Json>> documents(mine.size());
  std::vector<std::string> prints(mine.size());
  std::vector<std::size_t> unfinished;
  for (std::size_t k = 0; k < mine.size(); ++k) {
    prints[k] = fingerprint(sweep, points[mine[k]]);
    if (options.resume) documents[k] = finished_point(point_path(options.out_dir, mine[k]), prints[k]);
    if (documents[k]) {
      ++summary.resumed;
    } else {
      unfinished.push_back(k);
    }
  }
  std::string failure;
  bool interrupted = false;
  {
    ProgressBar bar(options.progress, sweep.name, mine.size(), summary.resumed, ranks);
    try {
      parallel_for(unfinished.size(), default_jobs(options.jobs, ranks), [&](std::size_t t) {
        const std::size_t k = unfinished[t];
        Json doc = point_document(sweep, points[mine[k]], prints[k]);
        io::write_file_atomically(point_path(options.out_dir, mine[k]), doc.dump(1) + "\n");
        documents[k] = std::move(doc);
        bar.point_done();
      });
      summary.computed = unfinished.size();
    } catch (const system::Interrupted&) {
      interrupted = true;
    } catch (const std::exception& e) {
      failure = e.what();
    }
    bar.finish();
  }
  // Every rank learns whether any failed or stopped, so none waits for a gather that
  // will not come.
  const int state = ranks.max_over_ranks(!failure.empty() ? 2 : interrupted ? 1 : 0);
  if (!failure.empty()) throw std::runtime_error(failure);
  if (state == 2)
    throw std::runtime_error(
        fmt::format("another rank failed (rank {} of {} stopped too)", ranks.rank(), ranks.size()));
  if (state == 1) {
    if (ranks.root()) {
      std::fprintf(stderr, "camstick: sweep %s stopped: the finished points are in %s; run again with --resume\n",
                   sweep.name.c_str(), (options.out_dir / "points").c_str());
    }
    throw system::Interrupted(system::stop_signal() ? system::stop_signal() : SIGINT);
  }
  Json batch = Json::array();
  for (auto& doc : documents) batch.push_back(std::move(*doc));
  const std::vector<std::string> gathered = ranks.gather_to_root(batch.dump());
  if (!ranks.root()) return summary;
  std::vector<Json> all(points.size());
  for (const std::string& text : gathered) {
    for (Json& doc : Json::parse(text)) {
      const auto index = doc["index"].get<std::size_t>();
      all.at(index) = std::move(doc);
    }
  }
  summary.summary_path = write_sweep_report(sweep, points, all, options);
  return summary;
}

}  // namespace camstick::experiments::sweep
