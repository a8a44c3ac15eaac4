#pragma once
/// Runs a sweep: every point's runs on a worker pool (experiments/parallel.h) and, under
/// mpirun, split over the ranks (point i on rank i mod K). Each finished point is one
/// atomic file DIR/points/point_NNNNNN.json holding a fingerprint of the sweep file, the
/// base scenario, the point and the code, so --resume skips exactly the points that are
/// finished and still current. Rank 0 gathers every point (through MPI, not the file
/// system) and writes DIR/results.csv, results.json, summary.md and plots/ (sweep_report.h)
/// as one output set (core/io/output_set.h; the points are kept in it): the same bytes for
/// any job count, rank count or interruption and resume. Ctrl-C (core/system/interrupt.h):
/// running points finish and are saved, none starts, and system::Interrupted is thrown.
#include <filesystem>

#include "core/io/output_ownership.h"
#include <string>

#include "experiments/sweep/mpi_ranks.h"
#include "experiments/sweep/sweep_definition.h"

namespace camstick::experiments::sweep {

struct SweepOptions {
  std::filesystem::path out_dir = "sweep_out";
  int jobs = 0;          ///< worker threads per rank (<= 0: cores / ranks on this node)
  bool resume = false;   ///< keep finished, current point files
  bool plots = true;     ///< draw the PNG plots (/usr/bin/python3 with matplotlib)
  bool progress = true;  ///< progress bar on stderr (points done, elapsed, ETA)
  std::string command_line;  ///< the reproducible command, for the outputs
};

struct SweepRunSummary {
  std::size_t points = 0, computed = 0, resumed = 0;
  std::filesystem::path summary_path;  ///< DIR/summary.md (rank 0, when complete)
};

/// Runs the sweep. Before any point is computed, refuses (InputError) an --out that is not
/// empty and not this sweep's earlier output (sweep_output_rules), on every rank.
SweepRunSummary run_sweep(const SweepDefinition& sweep, const SweepOptions& options, const MpiRanks& ranks);

/// What the sweep's output set may replace: an update of its earlier set, whose point files
/// (points/point_NNNNNN.json, written one by one while it runs, and the temporaries of a
/// killed run) are its own before any manifest names them; the sweep file and its scenario
/// are inputs.
io::OutputRules sweep_output_rules(const SweepDefinition& sweep);

}  // namespace camstick::experiments::sweep
