// camstick reproduce: the paper's simulated tables and figures.
#include <fmt/format.h>

#include <sstream>

#include "cli/command.h"
#include "cli/set_option.h"
#include "cli/validators.h"
#include "experiments/reproduce.h"

namespace camstick::cli {
namespace {

struct ReproduceArgs {
  experiments::ReproduceOptions options;
  std::vector<std::string> only, skip;
  long long seed = -1;
  bool no_figures = false;
  bool quiet = false;
  std::vector<std::string> overrides;
};

void setup_reproduce(CLI::App& app) {
  auto args = std::make_shared<ReproduceArgs>();
  args->options.scenario_dir = std::filesystem::path(CAMSTICK_SOURCE_DIR) / "scenarios";
  CLI::App* sub = app.add_subcommand("reproduce",
                                     "Run the paper's simulated experiments (E1-E6) and the extensions (U1, vision) "
                                     "and write paper_sim.md/.json and figures");
  sub->add_option("--out", args->options.out_dir, "Output directory")->capture_default_str();
  sub->add_option("--scenario-dir", args->options.scenario_dir, "Directory of the default scenarios")
      ->capture_default_str();
  CLI::Option* only =
      sub->add_option("--only", args->only, "Experiment ids to run (e.g. E1,E2); default all")->delimiter(',');
  sub->add_option("--skip", args->skip, "Experiment ids not to run (e.g. E2R, the rendered one); default none")
      ->delimiter(',')
      ->excludes(only);
  sub->add_option("--seed", args->seed, "Override every scenario's seed")->check(non_negative());
  sub->add_option("--max-duration", args->options.max_duration_s,
                  "Shorten every dataset to at most this many seconds (quick looks; not for results)")
      ->check(non_negative());
  sub->add_option("--max-datasets", args->options.max_datasets, "At most this many datasets per scenario")
      ->check(non_negative());
  sub->add_flag("--no-figures", args->no_figures, "Do not draw the PNG figures");
  sub->add_flag("--quiet", args->quiet, "No progress lines, no tables on stdout");
  add_set_option(sub, args->overrides);
  sub->add_option("--jobs", args->options.jobs,
                  "Experiments, and the datasets and cases inside each, run in parallel on this many threads each "
                  "(default: the cores; the same bytes for any)")
      ->check(positive());
  sub->callback([args] {
    args->options.overrides = config::parse_overrides(args->overrides);
    args->options.only = std::set<std::string>(args->only.begin(), args->only.end());
    if (!args->skip.empty()) args->options.only = experiments::all_but(args->skip);
    if (args->seed >= 0) args->options.seed = static_cast<std::uint64_t>(args->seed);
    args->options.figures = !args->no_figures;
    args->options.progress = !args->quiet;
    args->options.command_line = invoked_command_line();
    const auto summary = experiments::reproduce(args->options);
    if (!args->quiet) {
      for (const auto& r : summary.results) fmt::print("## {}: {}\n\n{}\n", r.id, r.title, r.markdown);
    }
    fmt::print("wrote {} and {}\n", summary.markdown_path.string(), summary.json_path.string());
  });
}

}  // namespace

CAMSTICK_REGISTER_COMMAND("reproduce", setup_reproduce);

}  // namespace camstick::cli
