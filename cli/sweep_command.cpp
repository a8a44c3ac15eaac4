// camstick sweep SWEEP.yaml [--jobs N] [--resume] [--out DIR] [--set key=value]: a
// parameter sweep on the worker pool, split over the ranks under mpirun.
#include <fmt/format.h>

#include "cli/command.h"
#include "cli/set_option.h"
#include "cli/validators.h"
#include "core/errors.h"
#include "core/io/relative_path.h"
#include "experiments/sweep/mpi_ranks.h"
#include "experiments/sweep/sweep_points.h"
#include "experiments/sweep/sweep_runner.h"

namespace camstick::cli {
namespace {

struct SweepArgs {
  std::string file;
  std::string out;
  int jobs = 0;
  bool resume = false;
  bool no_plots = false;
  bool quiet = false;
  std::vector<std::string> overrides;
};

/// The command as the outputs record it: what determines the bytes (the sweep file and
/// the overrides), not --jobs, --resume, --out or the rank count, which do not.
std::string reproducible_command(const SweepArgs& args) {
  std::string command = "camstick sweep " + io::relative_if_below(args.file, CAMSTICK_SOURCE_DIR);
  for (const std::string& o : args.overrides) command += " --set " + o;
  return command;
}

void run_sweep_command(const SweepArgs& args);

void setup_sweep(CLI::App& app) {
  auto args = std::make_shared<SweepArgs>();
  CLI::App* sub =
      app.add_subcommand("sweep",
                         "Run a parameter sweep (scenarios/sweeps/*.yaml): CSV, JSON, Markdown summary and plots; "
                         "threads with --jobs, ranks with mpirun");
  sub->add_option("sweep", args->file, "Sweep YAML file")->required();
  sub->add_option("--out", args->out, "Output directory (default sweep_out/NAME)");
  sub->add_option("--jobs", args->jobs, "Worker threads per rank (default: the cores, shared by the ranks of a node)")
      ->check(positive());
  sub->add_flag("--resume", args->resume, "Keep the finished points of an earlier, interrupted run in --out");
  sub->add_flag("--no-plots", args->no_plots, "Do not draw the PNG plots");
  sub->add_flag("--quiet", args->quiet, "No progress bar");
  add_set_option(sub, args->overrides);
  sub->callback([args] { run_sweep_command(*args); });
}

/// Runs the sweep; a Ctrl-C unwinds through MpiRanks (MPI_Finalize), so every rank ends cleanly.
void run_sweep_command(const SweepArgs& args_in) {
  const SweepArgs* args = &args_in;
  {
    // MPI first: under mpirun every rank reads the same files and builds the same points.
    experiments::MpiRanks ranks;
    experiments::sweep::SweepDefinition sweep = experiments::sweep::read_sweep(args->file);
    if (!args->overrides.empty()) {
      // --set changes the base scenario of every point, before the axes.
      std::vector<config::Override> extra = config::parse_overrides(args->overrides);
      sweep.fixed.insert(sweep.fixed.end(), extra.begin(), extra.end());
      sweep.text += "\n# --set " + fmt::format("{}", fmt::join(args->overrides, " --set "));
      for (const auto& point : experiments::sweep::make_points(sweep)) experiments::sweep::check_point(sweep, point);
    }
    experiments::sweep::SweepOptions options;
    options.out_dir =
        args->out.empty() ? std::filesystem::path("sweep_out") / sweep.name : std::filesystem::path(args->out);
    options.jobs = args->jobs;
    options.resume = args->resume;
    options.plots = !args->no_plots;
    options.progress = !args->quiet && ranks.root();
    options.command_line = reproducible_command(*args);
    const auto summary = experiments::sweep::run_sweep(sweep, options, ranks);
    if (ranks.root()) {
      fmt::print("sweep {}: {} points ({} computed, {} resumed) x {} seeds -> {}\n", sweep.name, summary.points,
                 summary.computed, summary.resumed, sweep.seeds, summary.summary_path.string());
    }
  }
}

}  // namespace

CAMSTICK_REGISTER_COMMAND("sweep", setup_sweep);

}  // namespace camstick::cli
