#pragma once
/// The scenario's `imu:` section: which devices carry a simulated IMU and its parameters.
///   imu: {devices: [1, 2] (1, 2 the controllers, 0 beside the camera), rate_hz, ...}
/// with the parameter keys of imu_model.h. Without the section no IMU is simulated.
/// Each IMU draws from its own stream "imu" of its device, so the tracker model (which
/// integrates the controller's IMU) and the IMU stream written to the dataset are the
/// same samples.
#include <vector>

#include "sim/imu/imu_model.h"
#include "sim/scenario.h"

namespace camstick::sim::imu {

struct ImuConfig {
  ImuParameters parameters;
  std::vector<int> devices;  ///< empty when the scenario has no IMU
};

/// Reads scenario.imu strictly (InputError naming the key).
ImuConfig imu_config(const Scenario& scenario);

/// The IMU frame F of `device` in the stick frame S: H1, H2 or C.
Pose T_S_I(const Scenario& scenario, int device);

/// The IMU of `device` of the dataset with seed `dataset_seed`.
ImuModel make_imu(const ImuParameters& parameters, std::uint64_t dataset_seed, int device);

}  // namespace camstick::sim::imu
