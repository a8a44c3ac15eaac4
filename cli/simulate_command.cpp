// camstick simulate SCENARIO --out DIR: writes the scenario's datasets.
#include <fmt/format.h>

#include "cli/command.h"
#include "cli/set_option.h"
#include "cli/validators.h"
#include "core/errors.h"
#include "core/io/counts_text.h"
#include "core/io/output_set.h"
#include "core/system/progress.h"
#include "core/vision/target_yaml.h"
#include "render/render_options.h"
#include "sim/scenario_overrides.h"
#include "sim/simulator.h"

namespace camstick::cli {
namespace {

struct SimulateArgs {
  std::string scenario;
  std::string out;
  int dataset = 0;
  long long seed = -1;
  std::vector<std::string> overrides;
};

void setup_simulate(CLI::App& app) {
  auto args = std::make_shared<SimulateArgs>();
  CLI::App* sub = app.add_subcommand("simulate", "Simulate a scenario and write its dataset directories");
  sub->add_option("scenario", args->scenario, "Scenario YAML file")->required();
  sub->add_option("--out", args->out, "Output directory (one dataset: DIR itself; several: DIR/dataset_N)")->required();
  sub->add_option("--dataset", args->dataset, "Only this dataset (1-based); default all")->check(non_negative());
  sub->add_option("--seed", args->seed, "Override the scenario's seed")->check(non_negative());
  add_set_option(sub, args->overrides);
  sub->callback([args] {
    sim::Scenario scenario = sim::load_scenario(args->scenario, config::parse_overrides(args->overrides));
    if (args->seed >= 0) scenario.seed = static_cast<std::uint64_t>(args->seed);
    // The sections later stages own are read strictly now, so that a typo under render:
    // is refused before a long simulation, not by `render` naming dataset.yaml (fusion:
    // and calibration: were read with the scenario).
    if (scenario.render) render::read_render_options(scenario.render, scenario.source);
    if (scenario.target) vision::read_target_section(scenario.target, scenario.source);
    if (args->dataset > scenario.dataset_count) {
      throw InputError(fmt::format("--dataset {}: scenario {} has {} datasets", args->dataset, args->scenario,
                                   scenario.dataset_count));
    }
    // The whole --out is one output set: a reused directory (an earlier `simulate` set)
    // loses its stale datasets and their fused/, vision/, images/ at once, when the new set
    // is complete; any other directory is refused before the simulation starts.
    io::OutputRules rules;
    rules.inputs = {args->scenario};
    io::OutputSet output(args->out, invoked_command_line(), rules);
    output.note("seed", std::to_string(scenario.seed));
    const int first = args->dataset > 0 ? args->dataset : 1;
    const int last = args->dataset > 0 ? args->dataset : scenario.dataset_count;
    system::Progress progress("simulate " + args->scenario);
    for (int index = first; index <= last; ++index) {
      const std::string relative = first == last ? "" : fmt::format("dataset_{}", index);
      const std::filesystem::path dir = std::filesystem::path(args->out) / relative;
      progress.begin_part(index - first, last - first + 1);
      const sim::SimulatedDataset dataset = [&] {
        const system::ScopedProgress reporting(progress);
        return sim::simulate(scenario, index);
      }();
      sim::write_dataset(dataset, scenario, output.staging() / relative);
      progress.clear();
      fmt::print(
          "dataset {} -> {}: {:.1f} s, {} + {} controller samples, {} images, {} target "
          "observations; not delivered: {}\n",
          index, dir.string(), dataset.duration_s, dataset.measured.controller_1.size(),
          dataset.measured.controller_2.size(), dataset.measured.images.size(),
          dataset.measured.target_in_camera.size(), io::counts_text(dataset.not_delivered));
    }
    output.commit();
    progress.finish();
  });
}

}  // namespace

CAMSTICK_REGISTER_COMMAND("simulate", setup_simulate);

}  // namespace camstick::cli
