#pragma once
/// The numeric analysis of E5 on plain data, for the experiment and for a dataset-level
/// caller (`camstick evaluate` on a recording): the target in the world from the chain
/// poses T_W_Hk X_k T_C_B of both controllers (the paper's equal-weight Ceres pose
/// optimization, core/handeye/combination.h), and each image's optical camera pose
/// T_W_B T_C_B^-1 against the tracked ones T_W_Hk X_k. No truth is needed; E5 adds the
/// comparison with the simulator's truth. Units: m, rad.
#include <vector>

#include "core/eval/statistics.h"
#include "core/geometry/types.h"
#include "core/handeye/combination.h"
#include "core/handeye/sample.h"

namespace camstick::experiments {

struct ChainAnalysis {
  handeye::CombinedPose T_W_B;  ///< the target in the world, from 2 chain poses per sample
  /// Optical against tracked camera pose through controller k (translation norm m, angle rad).
  std::vector<double> optical_vs_tracked_m[2], optical_vs_tracked_rad[2];
  Statistics translation[2], rotation[2];  ///< of the vectors above
  /// Distance of the target from the camera over the samples, |t_C_B| (m).
  Statistics range_m;
};

/// InputError when `samples` is empty (combine_poses needs a pose).
ChainAnalysis analyse_chain(const std::vector<handeye::HandEyeSample>& samples, const Pose& T_H1_C,
                            const Pose& T_H2_C);

}  // namespace camstick::experiments
