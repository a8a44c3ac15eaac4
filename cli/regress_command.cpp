// camstick regress [--baseline FILE] [--update] [--no-speed] [--set key=value]: the quick
// accuracy suite and a benchmark subset against a committed baseline; exit 1 on a regression.
#include <fmt/format.h>
#include <unistd.h>

#include "cli/command.h"
#include "cli/set_option.h"
#include "cli/validators.h"
#include "core/io/output_ownership.h"
#include "core/version.h"
#include "experiments/regress/regress_baseline.h"

namespace camstick::cli {
namespace {

struct RegressArgs {
  std::string baseline = std::string(CAMSTICK_SOURCE_DIR) + "/results/baseline.json";
  bool update = false;
  bool no_speed = false;
  std::string bench;
  int jobs = 0;
  std::vector<std::string> overrides;
};

/// The benchmark binary of this build: bench/camstick_bench beside cli/camstick.
std::string default_bench() {
  std::error_code error;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", error);
  return error ? "camstick_bench" : (self.parent_path().parent_path() / "bench" / "camstick_bench").string();
}

void run_regress(const RegressArgs& args) {
  using namespace experiments::regress;
  const std::vector<config::Override> overrides = config::parse_overrides(args.overrides);
  // Read the baseline first: a bad one is bad input before any work; --update replaces
  // only a baseline (read_baseline refuses any other file) in a place it can write.
  if (args.update) {
    io::check_output_file(args.baseline, "--baseline", io::output_set_kind(invoked_command_line()), {},
                          [](const std::filesystem::path&) { return true; });
  }
  std::optional<Baseline> baseline;
  if (!args.update || std::filesystem::exists(args.baseline)) baseline = read_baseline(args.baseline);
  fmt::print("accuracy suite ({} seeds per case):\n", kRegressSeeds);
  for (const std::string& line : accuracy_case_descriptions()) fmt::print("  {}\n", line);
  const AccuracyResult accuracy = run_accuracy_suite(overrides, args.jobs);
  std::optional<SpeedResult> speed;
  if (!args.no_speed) {
    // Printed so that it can be pasted into a shell (it is run as an argument vector); the
    // JSON output arguments that run_speed_suite adds are left out.
    std::vector<std::string> shown;
    for (const std::string& a : speed_benchmark_arguments()) {
      const bool plain = a.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_=./:-") ==
                         std::string::npos;
      std::string quoted = "'";
      for (const char c : a) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
      shown.push_back(plain ? a : quoted + "'");
    }
    fmt::print("speed: {} {}\n", args.bench.empty() ? default_bench() : args.bench, fmt::join(shown, " "));
    speed = run_speed_suite(args.bench.empty() ? default_bench() : args.bench);
  }
  const Comparison comparison = compare(baseline ? *baseline : Baseline{}, accuracy, speed);
  fmt::print("\n{}", format_table(comparison));
  if (args.update) {
    Baseline next;
    next.commit = git_commit();
    next.command = invoked_command_line();
    next.accuracy = accuracy;
    next.speed = speed ? speed : (baseline ? baseline->speed : std::nullopt);
    write_baseline(args.baseline, next);
    fmt::print("wrote {}\n", args.baseline);
    return;
  }
  if (comparison.regressions > 0) {
    fmt::print("{} regression{} against {} (commit {})\n", comparison.regressions,
               comparison.regressions == 1 ? "" : "s", args.baseline, baseline->commit);
    std::fflush(stdout);
    std::exit(1);
  }
  fmt::print("no regression against {} (commit {})\n", args.baseline, baseline->commit);
}

void setup_regress(CLI::App& app) {
  auto args = std::make_shared<RegressArgs>();
  CLI::App* sub = app.add_subcommand(
      "regress",
      "Regression benchmark: quick accuracy suite (E1-E6 and generalisation cases) and a benchmark subset "
      "against a baseline; exit 1 on a regression");
  sub->add_option("--baseline", args->baseline, "Baseline JSON")->capture_default_str();
  sub->add_flag("--update", args->update, "Write this run as the new baseline (no verdict)");
  sub->add_flag("--no-speed", args->no_speed, "Accuracy only (what CI runs)");
  sub->add_option("--bench", args->bench, "Benchmark binary (default: bench/camstick_bench of this build)");
  sub->add_option("--jobs", args->jobs, "Worker threads (default: the cores)")->check(positive());
  add_set_option(sub, args->overrides);
  sub->callback([args] { run_regress(*args); });
}

}  // namespace

CAMSTICK_REGISTER_COMMAND("regress", setup_regress);

}  // namespace camstick::cli
