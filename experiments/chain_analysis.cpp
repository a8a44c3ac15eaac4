#include "experiments/chain_analysis.h"

#include "core/geometry/pose_ops.h"

namespace camstick::experiments {

ChainAnalysis analyse_chain(const std::vector<handeye::HandEyeSample>& samples, const Pose& T_H1_C,
                            const Pose& T_H2_C) {
  std::vector<Pose> chain;
  chain.reserve(2 * samples.size());
  for (const handeye::HandEyeSample& s : samples) {
    chain.push_back(s.T_W_H1 * T_H1_C * s.T_C_B);
    chain.push_back(s.T_W_H2 * T_H2_C * s.T_C_B);
  }
  ChainAnalysis a;
  a.T_W_B = handeye::combine_poses(chain);
  std::vector<double> range;
  for (const handeye::HandEyeSample& s : samples) {
    const Pose T_W_C_optical = a.T_W_B.T * s.T_C_B.inverse();
    const Pose T_W_C_tracked[2] = {s.T_W_H1 * T_H1_C, s.T_W_H2 * T_H2_C};
    for (int k = 0; k < 2; ++k) {
      const PoseError e = pose_error(T_W_C_optical, T_W_C_tracked[k]);
      a.optical_vs_tracked_m[k].push_back(e.translation_m);
      a.optical_vs_tracked_rad[k].push_back(e.rotation_rad);
    }
    range.push_back(s.T_C_B.translation().norm());
  }
  for (int k = 0; k < 2; ++k) {
    a.translation[k] = compute_statistics(a.optical_vs_tracked_m[k]);
    a.rotation[k] = compute_statistics(a.optical_vs_tracked_rad[k]);
  }
  a.range_m = compute_statistics(range);
  return a;
}

}  // namespace camstick::experiments
