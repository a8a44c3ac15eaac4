// camstick hil SCENARIO [--duration S] [--rate-factor F] [--inject FAULT ...] [--out DIR]
// [--master URI] [--dataset N] [--filter NAME] [--no-outage] [--cpu N] [--player-lead MS] [--ros2 [--domain D]]:
// hardware in the loop (drivers/hil/hil.h). A simulated dataset is played onto a real ROS
// master in real time as a Vive driver publishes it, into `camstick node`; the report says
// how it compares with the truth and with `camstick fuse` on the same samples, its
// latency, drops and outage behaviour.
// Exit 0 when every check passed, 1 when one failed.
#include <fmt/format.h>

#include <chrono>

#include "cli/command.h"
#include "core/io/atomic_file.h"
#include "core/io/output_set.h"
#include "core/version.h"
#include "drivers/hil/hil.h"

namespace camstick::cli {
namespace {

void run_hil_command(drivers::HilOptions options) {
  const auto start = std::chrono::steady_clock::now();
  options.progress = [start](const std::string& line) {
    fmt::print(stderr, "[{:6.1f} s] {}\n",
               std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), line);
  };
  // The report, latencies, figure and the node's own outputs appear as one set; a run
  // that stops early (an error, Ctrl-C) leaves the earlier set as it was.
  const std::string command = invoked_command_line();
  const std::filesystem::path out = options.out_dir;
  io::OutputRules rules;
  rules.inputs = {options.scenario};
  io::OutputSet output(out, command, rules);
  options.out_dir = output.staging();
  const drivers::HilReport report = options.ros2 ? drivers::run_hil_ros2(options) : drivers::run_hil(options);
  const std::string markdown = report.markdown(command, git_commit());
  output.write("report.md", markdown);
  output.write("report.json", report.json(command, git_commit()));
  output.commit();
  fmt::print("{}", markdown);
  fmt::print("report: {}\n", (out / "report.md").string());
  if (!report.passed) throw std::runtime_error(fmt::format("hil: {} check(s) failed", report.failures.size()));
}

void setup_hil(CLI::App& app) {
  auto options = std::make_shared<drivers::HilOptions>();
  auto out = std::make_shared<std::string>("hil_out");
  auto no_outage = std::make_shared<bool>(false);
  CLI::App* sub = app.add_subcommand(
      "hil",
      "Hardware in the loop: a simulated run played onto a real roscore into `camstick node`, checked against "
      "the truth and `camstick fuse`");
  sub->add_option("scenario", options->scenario, "Scenario file (e.g. scenarios/paper_square.yaml)")->required();
  sub->add_option("--duration", options->duration_s, "Played duration in s of scenario time (default 20)");
  sub->add_option("--rate-factor", options->rate_factor, "Wall-clock speed factor (default 1: real time)");
  sub->add_option("--inject", options->faults,
                  "Faults kind:device:args (device 0 = both): dropout:D:T0:T1, jump:D:T0:T1:DX_M, reorder:D:P, "
                  "repeat:D:P, nan:D:P, invalid:D:P, quaternion:D:P:NORM");
  sub->add_option("--dataset", options->dataset, "Dataset of the scenario (default 1)");
  sub->add_option(
      "--merge-max-wait", options->merge_max_wait_s,
      "The node's merge_max_wait_s in s when IMU topics are played (default 0.2; the node's own default is 0.02)");
  sub->add_option("--filter", options->filter,
                  "The node's filter (default eskf); imu-eskf and imu-eskf-gm also play the scenario's IMU streams as "
                  "sensor_msgs/Imu");
  sub->add_option(
      "--cpu", options->cpu,
      "Pin the player and the node under test to this CPU (default -1: no pinning); see docs/ros_node.md, Latency");
  auto lead_ms = std::make_shared<double>(0.0);
  sub->add_option("--player-lead", *lead_ms,
                  "The player wakes this many ms before each message and waits actively for its time (default 0; "
                  "at most 4), so its own wake-up stays out of the latency");
  sub->add_flag("--no-outage", *no_outage, "Do not make the controllers disappear mid-run");
  sub->add_option("--master", options->master_uri, "Use this ROS master (default: start a roscore on a free port)");
  sub->add_flag("--ros2", options->ros2,
                "Over ROS 2: a Fast DDS player as libsurvive_ros2 publishes, `camstick node --ros2` on Cyclone DDS, "
                "a Fast DDS recorder, all on the loopback (docs/ros2_node.md)");
  sub->add_option("--domain", options->domain_id,
                  "With --ros2: the DDS domain (ROS_DOMAIN_ID) of the run (default: 100 + process id % 100)");
  sub->add_option("--out", *out, "Output directory (default hil_out)");
  sub->callback([options, out, no_outage, lead_ms] {
    options->out_dir = *out;
    options->player_lead_s = 1e-3 * *lead_ms;
    options->outage = !*no_outage;
    run_hil_command(*options);
  });
}

}  // namespace

CAMSTICK_REGISTER_COMMAND("hil", setup_hil);

}  // namespace camstick::cli
