#pragma once
/// Hardware in the loop (`camstick hil`): a simulated dataset played onto a real ROS
/// master in real time exactly as a Vive driver publishes it (vive_ros: tf2_msgs/TFMessage
/// on /tf, world -> controller_1 / controller_2, one message per controller and sample,
/// stamped with the acquisition time; image stamps as sensor_msgs/CameraInfo; for an
/// IMU-aided filter the controllers' IMUs as sensor_msgs/Imu, as libsurvive does), into the
/// node under test (`camstick node`, spawned as its own process: the code users run),
/// whose output is recorded and compared with the truth and with the offline fusion
/// (`camstick fuse`'s library call) on exactly the samples played. Faults of
/// sim/fault_injection can be injected into the played stream; by default a controller
/// disappears mid-run and both disappear for a while, and come back. Plain C++ interface.
/// The run's steps that no middleware is part of are drivers/hil/hil_steps.h; the ROS 1
/// player, recorder and client are drivers/hil/ros1/.
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "drivers/live/latency_histogram.h"

namespace camstick::drivers {

struct HilOptions {
  std::string scenario;      ///< scenario file
  int dataset = 1;           ///< 1-based dataset of the scenario
  double duration_s = 20.0;  ///< played duration (s of the scenario's time)
  double rate_factor = 1.0;  ///< wall-clock speed (2: twice as fast); stamps stay the scenario's
  /// Faults, each "kind:device:args" (device 0: both): dropout:D:T0:T1, jump:D:T0:T1:DX_M,
  /// reorder:D:P, repeat:D:P, nan:D:P, invalid:D:P, quaternion:D:P:NORM (P a probability).
  std::vector<std::string> faults;
  /// The default outage: controller 2 gone over [0.4, 0.5) of the duration, both
  /// controllers over [0.7 D, 0.7 D + 0.3 s).
  bool outage = true;
  /// The node's filter (any registered one). One that takes IMU samples (imu-eskf, imu-eskf-gm) also gets the
  /// scenario's IMU streams, played as sensor_msgs/Imu on /controller_<d>/imu.
  std::string filter = "eskf";
  /// The node's merge_max_wait_s (s) when IMU topics are played. Longer than the node's
  /// default 0.02 s: on a loaded machine one connection can lag another by tens of ms, and
  /// the check is equality with fuse (a wait that ran out is counted in the report).
  double merge_max_wait_s = 0.2;
  /// Pin the player and the node under test to this CPU (-1: no pinning). A message that
  /// wakes a thread on an idle CPU waits for that CPU to wake (on a VM: for the hypervisor
  /// to run it); on one CPU the chain player -> node -> fused publish stays on a running one.
  int cpu = -1;
  /// The player wakes this long (s) before each message's time and waits for it actively,
  /// so that the latency measures the transport and the node, not the player's sleep (a
  /// real driver is woken by its device instead, with a wake-up of its own that is not the
  /// node's). 0: it sleeps to the time. The active wait yields the CPU at every turn
  /// (sched_yield), so that the node sharing it (`cpu`) is not held back while it handles
  /// the message just published. Costs up to lead / 4 ms of a core at 250 Hz and rate
  /// factor 1; with IMU topics (1 ms apart) or a faster rate factor, a lead of the events'
  /// spacing or more keeps the player waiting actively (and yielding) all the time.
  double player_lead_s = 0.0;
  std::string master_uri;  ///< use this master; empty: start a roscore of our own
  /// Over ROS 2 instead (run_hil_ros2): the player and recorder on Fast DDS, the node on
  /// Cyclone DDS, everything on the loopback, in DDS domain `domain_id`.
  bool ros2 = false;
  int domain_id = -1;  ///< ROS 2 only; -1: one from this process's id (in 100..199)
  /// The camstick program; empty: the launcher `camstick` beside this process's
  /// executable, else that executable.
  std::string node_binary;
  std::filesystem::path out_dir;                     ///< report, latencies, the node's outputs (node/)
  bool plot = true;                                  ///< latency figure via /usr/bin/python3 matplotlib
  std::function<void(const std::string&)> progress;  ///< progress lines (may be empty)
};

struct HilReport {
  std::string scenario;
  /// What was played onto what, one sentence part for the report.
  std::string played_onto =
      "onto a real ROS master (tf world -> controller_1/2, one message per controller and sample; image stamps as "
      "CameraInfo; the IMU samples as sensor_msgs/Imu when the filter uses them) into `camstick node`";
  double duration_s = 0, rate_factor = 1;
  std::vector<std::string> faults;
  std::map<std::string, long> injected;  ///< fault kind -> samples changed
  std::string filter;
  double merge_max_wait_s = 0;  ///< the node's, when IMU topics were played (else 0)
  int cpu = -1;                 ///< the CPU the player and the node ran on (-1: any)
  std::vector<int> node_cpus;   ///< the CPUs the node says it may run on
  double player_lead_s = 0;     ///< the player's active wait before each message (s)
  long played[2] = {0, 0};      ///< samples published per controller
  long imu_played = 0, node_imu_received = 0, node_imu_not_used = 0;
  long node_merge_timed_out = 0;              ///< samples the node's connection merge released after its wait
  long node_merge_misordered = 0;             ///< ... and after a sample fuse reads after them
  long node_received[2] = {0, 0};             ///< what the node counted
  long dropped = 0;                           ///< played - received, both controllers
  long node_out_of_order = 0;                 ///< the node's out_of_order rejections
  std::map<std::string, long> node_rejected;  ///< by reason
  long fused_published = 0, fused_recorded = 0, fused_reordered = 0;
  long images_played = 0, images_answered = 0, images_valid = 0;
  // Equality with the offline fusion on the same samples (max over matched stamps).
  long equality_compared = 0, equality_mismatched_validity = 0;
  double equality_max_translation_m = 0, equality_max_rotation_rad = 0;
  long equality_images_compared = 0, equality_images_mismatched_validity = 0;
  double equality_images_max_translation_m = 0, equality_images_max_rotation_rad = 0;
  std::string offline_call;  ///< "fuse_dataset" or "fuse (stream)"
  // Accuracy of the node's per-image answers against the truth.
  double truth_mean_translation_mm = 0, truth_max_translation_mm = 0;
  double truth_mean_rotation_deg = 0, truth_max_rotation_deg = 0;
  LatencySummary latency;       ///< input publish -> fused message received (recorder side)
  LatencySummary node_latency;  ///< message stamp -> fused publish, as the node measured it (whole run)
  /// Of node_latency, the node's own part: the message's callback -> fused publish.
  LatencySummary node_in_node;
  /// The player's part: its publish of a sample after the sample's scheduled wall time
  /// (the wake-up of a thread on this machine; a driver stamping at acquisition has it too),
  /// reordered samples left out. Percentiles of parts do not add up: what remains of the
  /// stamp -> publish latency beside these two (the transport) is not measured on its own.
  LatencySummary player_late;
  // Outage behaviour (when options.outage).
  long one_controller_window_published = 0, one_controller_window_expected = 0;
  double invalid_after_s = -1;   ///< wall s from the last sample before the outage to "invalid" in diagnostics
  double recovery_after_s = -1;  ///< wall s from the first sample after the outage to a fused pose
  long outage_images = 0, outage_images_invalid = 0;
  double timeout_s = 0;
  bool passed = false;
  std::vector<std::string> failures;

  const char* verdict_word() const { return passed ? "passed" : "FAILED"; }
  std::string markdown(const std::string& command, const std::string& commit) const;
  std::string json(const std::string& command, const std::string& commit) const;
};

/// Runs the loop; throws InputError for bad options, std::runtime_error when the ROS side
/// fails (no master, node does not come up).
HilReport run_hil(const HilOptions& options);
/// The same over ROS 2 (drivers/hil/ros2/): the simulated Vive played as libsurvive_ros2
/// publishes it (libsurvive_world -> one tf frame per tracker serial, a static world ->
/// libsurvive_world on /tf_static) from this process on Fast DDS, into `camstick node
/// --ros2` on Cyclone DDS, recorded on Fast DDS; the same steps and checks.
HilReport run_hil_ros2(const HilOptions& options);

/// The node's diagnostics as they arrive (drivers/hil/ros1/ros_client.h listens).
struct DiagnosticRecord {
  double wall_s = 0;  ///< when it arrived (wall clock, s)
  int level = 0;      ///< 0 OK, 1 WARN, 2 ERROR
  std::string message;
  std::map<std::string, std::string> values;
};

}  // namespace camstick::drivers
