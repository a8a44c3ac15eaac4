#pragma once
/// The wall time of each experiment of a `camstick reproduce` run (s), kept beside the
/// report as timings.json and timings.md: the next run's ETA weighs the experiments by
/// them (their costs differ by three orders of magnitude, so a mean per experiment says
/// little), and they are the measured times the README points to. A run with --only keeps
/// the earlier times of the experiments it did not run, each with its command and commit.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace camstick::experiments {

struct ExperimentTiming {
  double seconds = 0.0;  ///< wall time of the experiment in its run (s)
  std::string command, commit;
};

struct ReproduceTimings {
  std::map<std::string, ExperimentTiming> experiments;  ///< by experiment id
  std::string command, commit;  ///< of the run that wrote the file
  int jobs = 1;
  double wall_s = 0.0;          ///< that run's whole wall time (s)

  /// The times in `dir`/timings.json; empty when the file is absent. A file that does not
  /// parse is not an error (it only weighs an ETA and keeps earlier times): `problem` then
  /// says why it was not read, and the next file holds this run's times only.
  static ReproduceTimings load(const std::filesystem::path& dir, std::string& problem);
  std::string json() const;
  /// A table of the experiments' times with the run each comes from.
  std::string markdown() const;
};

/// An ETA for a run of `ids` on a pool of `jobs` threads that takes them in order, from
/// the expected time of each: its time in `previous` (measured with the same sharing of
/// the machine), else the mean of the known ones (1 s each when none is known), scaled by
/// how the finished ones compared with their expected times. The ETA is when the pool
/// would finish: each running experiment's expected rest, then the waiting ones given in
/// order to the first free thread.
class WeightedEta {
 public:
  WeightedEta(const std::vector<std::string>& ids, const ReproduceTimings& previous, int jobs);
  /// Experiment `id` started `elapsed_s` (s) after the run began.
  void started(const std::string& id, double elapsed_s);
  /// Marks `id` done at `elapsed_s` (s) and returns the estimated remaining wall time (s).
  double finished(const std::string& id, double elapsed_s);
  bool weighted() const { return weighted_; }

 private:
  std::vector<std::string> order_;
  std::map<std::string, double> expected_s_, started_s_, took_s_;
  int jobs_ = 1;
  bool weighted_ = false;
};

}  // namespace camstick::experiments
