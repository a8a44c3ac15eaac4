#pragma once
/// The dataset directory (docs/dataset_format.md), as data:
///   dataset.yaml                  metadata (DatasetMetadata: source, rates, camera, stick,
///                                 simulation facts, the embedded scenario)
///   tracking/controller_1.tum     measured T_W_H1 at the tracking rate
///   tracking/controller_2.tum     measured T_W_H2
///   tracking/imu_<d>.csv          optional IMU stream of device d (imu_csv.h)
///   tracking/optical_<d>.csv      optional optical-only fixes of controller d with their
///                                 covariance, from a tracker that fuses its IMU into
///                                 controller_<d>.tum (optical_fix_csv.h)
///   vision/target_in_camera.tum   T_C_B per image in which the target was found
///   images/images.csv             image timestamps (s) and file names (PNG optional)
///   truth/                        simulation only, each part optional: controller_1.tum,
///                                 controller_2.tum, camera.tum, camera_at_images.tum,
///                                 handeye.yaml (X_1, X_2, T_W_B), target.yaml (T_W_B)
/// Reading and writing are core/io/dataset_io.h.
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/camera/fisheye_camera.h"
#include "core/io/tum.h"
#include "core/stream/imu_sample.h"
#include "core/stream/pose_sample.h"

namespace camstick {

/// One image of the dataset: its timestamp (s) and file name relative to images/.
struct ImageStamp {
  double t_s = 0.0;
  std::string file;
};

/// The truth of a simulated dataset (absent for recordings); every part is optional:
/// an empty trajectory was not in truth/, and has_handeye / has_target say whether the
/// poses were (identity otherwise).
struct DatasetTruth {
  Trajectory controller_1, controller_2, camera, camera_at_images;  ///< T_W_H1, T_W_H2, T_W_C
  Pose T_H1_C = Pose::Identity(), T_H2_C = Pose::Identity();        ///< X_1, X_2 (m)
  Pose T_W_B = Pose::Identity();                                    ///< the target in the world (m)
  bool has_handeye = false;                                         ///< X_1 and X_2 were given
  bool has_target = false;                                          ///< T_W_B was given
  /// Further files of truth/ a producer writes verbatim (name -> content), e.g. the
  /// simulator's camera_kinematics.csv; not read back.
  std::map<std::string, std::string> extra_files;
};

/// The scenario text a simulated dataset.yaml embeds under `scenario:`, parsed once when
/// the dataset is loaded. `root` carries marks whose lines are those of dataset.yaml, so
/// every error about a section names dataset.yaml:LINE.
struct EmbeddedScenario {
  std::string text;    ///< the scenario YAML as written by `simulate`
  std::string source;  ///< dataset.yaml's path, for messages
  int first_line = 1;  ///< line of dataset.yaml holding the scenario's first line
  YAML::Node root;     ///< the parsed scenario (a mapping)
  /// `text` preceded by first_line - 1 empty lines: parsing it gives dataset.yaml's lines.
  std::string text_with_file_lines() const;
  /// The scenario's top-level section `key` (a null node when absent).
  YAML::Node section(const std::string& key) const;
};

/// The stick's design geometry as the producer knew it (m).
struct StickDesign {
  Pose T_S_H1 = Pose::Identity(), T_S_H2 = Pose::Identity(), T_S_C = Pose::Identity();
};

/// What a simulator records about how the dataset was generated.
struct SimulationInfo {
  std::string scenario_name, scenario_file;
  std::uint64_t scenario_seed = 0, dataset_seed = 0;
  int dataset_index = 1;
  double duration_s = 0.0;
  std::string tracker_noise_profile, vision_profile;
  std::map<std::string, long> not_delivered;  ///< samples/images not delivered, by reason
};

/// dataset.yaml, typed. Only `source` is required; every producer fills what it knows.
struct DatasetMetadata {
  std::string source = "recording";      ///< "simulation", "libsurvive", "rosbag", "euroc", ...
  std::string camstick_version, commit;  ///< of the program that wrote the dataset
  /// The dataset's times t_s are seconds since this instant (ns; e.g. the Unix time of a
  /// recording's first sample, so exports can restore absolute stamps). 0 when the times
  /// are absolute already or simulated.
  std::int64_t time_origin_ns = 0;
  double tracking_hz = 0.0, camera_hz = 0.0;  ///< nominal rates (Hz), 0 when not known
  std::optional<FisheyeCamera> camera;        ///< intrinsics, when known
  std::optional<StickDesign> stick;
  std::optional<SimulationInfo> simulation;
  std::optional<EmbeddedScenario> scenario;
  /// An importer's facts (input file and hash, objects, counts of skipped lines), as
  /// strings under `provenance:`.
  std::map<std::string, std::string> provenance;
};

struct Dataset {
  std::filesystem::path directory;
  DatasetMetadata metadata;
  Trajectory controller_1, controller_2;  ///< measured T_W_H1, T_W_H2
  Trajectory target_in_camera;            ///< measured T_C_B
  /// IMU streams by device (0 beside the camera, 1 and 2 on the controllers), each in
  /// time order; empty when the dataset has none.
  std::map<int, std::vector<ImuSample>> imu;
  /// The tracker's optical fixes by controller (1, 2), each in time order with its
  /// covariance; empty when the tracker gave none (optical_fix_csv.h).
  std::map<int, std::vector<PoseSample>> optical_fixes;
  std::vector<ImageStamp> images;
  std::optional<DatasetTruth> truth;

  /// Both controllers' samples merged in time order (device 1 first at equal stamps):
  /// the PoseStream that fusion consumes.
  std::vector<PoseSample> pose_stream() const;
  /// Every IMU sample in time order (lower device first at equal stamps), the form
  /// fusion::fuse takes.
  std::vector<ImuSample> imu_stream() const;
  /// Both controllers' optical fixes merged in time order (device 1 first at equal
  /// stamps), with their covariances; empty without any.
  std::vector<PoseSample> optical_fix_stream() const;
};

}  // namespace camstick
