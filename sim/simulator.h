#pragma once
/// The world generator: the stick moving along the scenario's motion, the two
/// controllers measured through the tracker noise profile at the tracking rate, the
/// image timestamps at the camera rate, and T_C_B ("oracle vision": the true target
/// pose in the camera with the vision profile's noise) where the target is in view.
/// It produces exactly what a driver produces (a time-ordered PoseStream, image stamps,
/// target observations) plus the truth.
#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "core/io/dataset.h"
#include "core/stream/imu_sample.h"
#include "sim/motion.h"
#include "sim/scenario.h"

namespace camstick::sim {

struct SimulatedDataset {
  int index = 1;           ///< 1-based dataset number within the scenario
  std::uint64_t seed = 0;  ///< dataset seed (sim::dataset_seed)
  double duration_s = 0.0;
  /// What a driver would deliver: both controllers' measured samples in time order
  /// (device 1 before device 2 at equal stamps), images, target observations and the
  /// IMU streams of the scenario's `imu:` devices.
  Dataset measured;
  /// The delivered valid samples as the tracker gave them, with their covariances, in the
  /// order of measured's pose stream; kept only when the profile gives a covariance (e.g.
  /// `lighthouse`). Otherwise they are measured's pose stream itself, and this stays empty
  /// (hundreds of MB fewer for the paper's datasets): read them with delivered_samples().
  std::vector<PoseSample> delivered;
  /// The delivered valid samples: `delivered`, or measured's pose stream when it is empty.
  std::vector<PoseSample> delivered_samples() const { return delivered.empty() ? measured.pose_stream() : delivered; }
  /// Truth at the tracking stamps: T_W_S, T_W_H1, T_W_H2, T_W_C.
  Trajectory truth_stick, truth_controller_1, truth_controller_2, truth_camera;
  /// Truth at the true exposure times of the images: T_W_C and T_C_B.
  Trajectory truth_camera_at_images, truth_target_in_camera;
  Pose T_H1_C = Pose::Identity(), T_H2_C = Pose::Identity(), T_W_B = Pose::Identity();
  /// Samples or images the generator did not deliver, by reason (e.g. "dropout",
  /// "target_not_in_view").
  std::map<std::string, long> not_delivered;
};

/// Whether simulate() draws the scenario's IMU streams. An experiment that never reads
/// them skips them: at 1000 Hz per device they are most of a dataset's cost, and since
/// they draw from random streams of their own every other sample stays the same
/// (Simulator.SkippingTheImuStreamsChangesNoOtherSample).
enum class ImuStreams { kSimulate, kSkip };

/// The images of a dataset: when each was exposed and the stamp it carries (s).
struct ImageTime {
  double exposure_s;  ///< true exposure time, (i + 1/2) / camera_hz plus the jitter (s)
  double stamp_s;     ///< exposure_s + rates.camera_time_offset_s: what the dataset records (s)
  long frame;         ///< i, the image's number (its file name)
};

/// The image times of dataset `index` exactly as simulate() draws them (the camera.jitter
/// stream of the dataset's seed), in order, with the stamps that do not increase left
/// out and added to `*not_increasing` (when given).
std::vector<ImageTime> image_times(const Scenario& scenario, int index, long* not_increasing = nullptr);

/// simulate()'s images of dataset `index`, added to `out` exactly as simulate() draws them
/// (from the dataset's `motion` and the vision streams of its seed): the image stamps and
/// files, the truth at their exposures, the oracle's target observations and the images'
/// not-delivered counts. For an experiment that needs the images of a scenario variant
/// whose tracking is unchanged (e.g. another camera_time_offset_s) beside a dataset it
/// already has, without simulating the tracking again.
void simulate_images(const Scenario& scenario, int index, const Motion& motion, SimulatedDataset& out);

/// Simulates dataset `index` (1-based) of the scenario (with kSkip, measured.imu stays
/// empty; a tracker that fuses its own IMU, e.g. `lighthouse`, still does).
SimulatedDataset simulate(const Scenario& scenario, int index, ImuStreams imu_streams = ImuStreams::kSimulate);

/// The dataset directory's content: the measured part with its metadata (source
/// "simulation", the scenario embedded) and the truth.
Dataset dataset_to_write(const SimulatedDataset& dataset, const Scenario& scenario);

/// InputError naming the scenario file, line and key when the section the simulator keeps
/// raw for a later stage (target) is malformed (calibration and fusion are read at load).
void validate_embedded_sections(const Scenario& scenario);

/// Writes the dataset directory (docs/dataset_format.md) through io::write_dataset (every file
/// atomically): dataset.yaml, tracking/, vision/, images/images.csv and truth/. The
/// scenario's sections are validated first (validate_embedded_sections).
void write_dataset(const SimulatedDataset& dataset, const Scenario& scenario, const std::filesystem::path& directory);

}  // namespace camstick::sim
