#pragma once
/// The steps of a HIL run (drivers/hil/hil.h) that no middleware is part of, each on its own
/// so that it can be tested and so that the ROS 1 HIL (drivers/hil/ros1/) and one over
/// another middleware run the same ones: validate, simulate, inject, write the node's
/// configuration, spawn the node, play (the timing; the middleware publishes), take the
/// node's counts, compare with the offline fusion, latency, outage, verdict. Times: s of
/// the scenario's time unless "wall" (s of CLOCK_REALTIME, the clock a driver stamps with).
#include <sys/types.h>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "core/fusion/filter.h"
#include "core/fusion/options.h"
#include "core/io/calibration_file.h"
#include "core/io/dataset.h"
#include "drivers/hil/hil.h"
#include "drivers/hil/hil_process.h"
#include "drivers/live/node_config.h"
#include "drivers/live/node_summary.h"
#include "sim/scenario.h"
#include "sim/simulator.h"

namespace camstick::drivers::hil {

/// The wall clock (s) a driver stamps its messages with.
double wall_now();

/// 1. InputError for options out of range, before any work.
void validate(const HilOptions& options);

/// 2. The scenario's dataset options.dataset, simulated over options.duration_s.
struct SimulatedRun {
  sim::Scenario scenario;
  sim::SimulatedDataset simulated;
  fusion::FusionOptions fusion;  ///< the scenario's fusion options
};
SimulatedRun simulate(const HilOptions& options);

/// The default outage (HilOptions::outage): controller 2 gone over [a0, a1), both over [b0, b1).
struct OutageWindows {
  double a0 = 0, a1 = 0, b0 = 0, b1 = 0;
  static OutageWindows of(double duration_s);
};

/// 3. What is played: the simulated samples with the outage and the faults injected, the
/// image stamps, and the controllers' IMU samples when the filter takes them.
struct PlayedInput {
  std::vector<PoseSample> stream;  ///< in arrival order (reordered faults stay reordered)
  std::vector<ImageStamp> images;
  std::vector<ImuSample> imu;  ///< devices 1 and 2 only
  std::set<int> imu_devices;
  std::map<std::string, long> injected;  ///< fault kind -> samples changed
  /// Only removals and jumps were injected: the stream is still a dataset's, and the
  /// offline reference is fuse_dataset itself.
  bool dataset_like = true;
  OutageWindows outage;
};
PlayedInput inject(const HilOptions& options, const SimulatedRun& run);

/// Applies one fault spec ("kind:device:args", HilOptions::faults) to `stream`; returns the
/// kind and the number of samples changed (InputError for a malformed spec).
std::pair<std::string, long> inject_fault(std::vector<PoseSample>& stream, const std::string& spec, std::uint64_t seed);

/// The report's account of the run (scenario, duration, rate, faults and what they changed,
/// filter, CPU, the player's lead, the merge's wait when IMUs are played), the same for
/// every middleware; the caller adds where it was played onto.
HilReport report_of_run(const HilOptions& options, const PlayedInput& input);

/// 4. The configuration of the node under test: tf input as vive_ros publishes it, image
/// stamps as CameraInfo, the IMU topics of `input`, the calibration file, outputs in node_out.
NodeConfig node_config(const HilOptions& options, const SimulatedRun& run, const PlayedInput& input,
                       const std::filesystem::path& calibration_file, const std::filesystem::path& node_out);
/// Writes out/handeye.yaml (the simulation's truth) and out/node.yaml (`config`); returns the calibration.
CalibrationFile write_node_inputs(const std::filesystem::path& out, const SimulatedRun& run, const NodeConfig& config);

/// 5. The program to start as the node: options.node_binary, else the launcher `camstick`
/// beside this executable when there is one, else this executable.
std::string node_program(const HilOptions& options);
/// Starts `program node --config out/node.yaml` (plus the middleware's `extra_arguments`)
/// with `environment`, its stdout and stderr into out/node.stdout and out/node.stderr.
pid_t spawn_node(const std::string& program, const std::filesystem::path& out,
                 const std::map<std::string, std::string>& environment,
                 const std::vector<std::string>& extra_arguments);
/// The end of the node's stderr, for error messages ("" when there is none).
std::string node_stderr(const std::filesystem::path& out);
/// Waits until `ready()` (polled every 20 ms) for up to timeout_s: std::runtime_error
/// "the node under test did not WHAT within T s" when the time runs out, or with the
/// node's stderr when the node exits first (the guard then knows it stopped); Ctrl-C
/// ends the wait (system::throw_if_interrupted).
void wait_for_node(NodeGuard& guard, const std::function<bool()>& ready, double timeout_s, const std::string& what,
                   const std::filesystem::path& out);

/// 6. The events played, in the order of the causal ordering rule (core/fusion/causal_order.h).
struct PlayEvent {
  enum class Kind { kSample, kImage, kImu };
  double t_s;
  Kind kind;
  std::size_t index;  ///< into PlayedInput::stream, images or imu
};
std::vector<PlayEvent> play_order(const PlayedInput& input);

/// What the player measured: per sample of the stream its publish wall time; the player's
/// wake-up after each sample's scheduled time (reordered samples left out); the samples
/// played at each message stamp (ns), in play order.
struct PlayLog {
  std::int64_t origin_ns = 0;  ///< the stamp of scenario time 0
  std::vector<double> publish_wall_s;
  std::vector<double> player_late_s;
  std::map<std::int64_t, std::vector<std::size_t>> samples_at_stamp;
};

/// The middleware's side of the player: publishes one event stamped origin_ns + t (a
/// sample's returns the stamp, ns, of the message it sent).
struct Publisher {
  std::function<std::int64_t(const PoseSample&, std::int64_t origin_ns)> sample;
  std::function<void(const ImageStamp&, std::int64_t origin_ns)> image;
  std::function<void(const ImuSample&, std::int64_t origin_ns)> imu;
};

/// Plays `events` in real time: stamps origin + t, each published at wall time
/// origin + t / rate_factor (the origin: the whole second 0.3 s from now), as a driver
/// stamps what it acquires. Counts what it played into `report` (played, imu_played,
/// images_played); progress lines through options.progress.
PlayLog play(const HilOptions& options, const PlayedInput& input, const std::vector<PlayEvent>& events,
             const Publisher& publish, HilReport& report);

/// 7. A fused pose the recorder received.
struct RecordedPose {
  double receive_wall_s;
  std::int64_t stamp_ns;
  Pose T_W_C;
};

/// 8. The node's own counts (its node.yaml) into the report.
void take_node_summary(const NodeSummary& summary, const std::vector<RecordedPose>& recorded, HilReport& report);

/// 9. The offline fusion (`camstick fuse`'s library call) on exactly the played samples,
/// with the node's configuration (stamps through the ns, as the node reads them; a sample
/// flagged invalid as the NaN translation the player sends).
struct OfflineReference {
  std::vector<fusion::CameraEstimate> at_tracking, at_images;
  std::string call;  ///< which library call
};
OfflineReference offline_reference(const PlayedInput& input, const CalibrationFile& calibration,
                                   const NodeConfig& config);

/// The node's answers against the offline ones: the live messages and camera.tum stamp by
/// stamp, groundtruth_per_image.csv image by image (and against the truth at the images).
void compare(const OfflineReference& offline, const std::vector<RecordedPose>& recorded,
             const std::filesystem::path& node_out, const SimulatedRun& run, std::int64_t origin_ns, HilReport& report);

/// 10. Latency: input published -> fused message received (the k-th message of a stamp
/// against the k-th sample played at that stamp), written to out/latency.csv; the player's
/// wake-up. Returns the latencies (s).
std::vector<double> latency(const std::vector<RecordedPose>& recorded, const PlayLog& log,
                            const std::filesystem::path& out, HilReport& report);

/// 11. The outage's behaviour: fused poses on one controller, 'invalid' in the
/// diagnostics, the recovery, the images of the outage.
void outage(const PlayedInput& input, const PlayLog& log, const std::vector<RecordedPose>& recorded,
            const std::vector<DiagnosticRecord>& diagnostics, const std::filesystem::path& node_out, double timeout_s,
            HilReport& report);

/// 12. The checks: report.failures and report.passed.
void verdict(const HilOptions& options, HilReport& report);

/// The latency figure (out/latency.png, via the build's Python); a failure is a failed check.
void plot_latency(const HilOptions& options, const SimulatedRun& run, const std::filesystem::path& out,
                  HilReport& report);

}  // namespace camstick::drivers::hil
