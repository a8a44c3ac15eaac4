#pragma once
/// Agreement of the two controllers' camera poses: with X_1 and X_2 applied, each
/// controller gives a camera pose, T_W_C1 = T_W_H1 X_1 and T_W_C2 = T_W_H2 X_2; for a
/// rigid stick and a perfect calibration and tracker they coincide. TF_cams(t) =
/// T_C1_C2 = T_W_C1^-1 T_W_C2 measures calibration and tracking error together (the
/// paper's "transformation between the two propagated camera poses", Sec. 4.2). It is
/// evaluated at every stamp of controller 1, with controller 2 looked up at that stamp.
#include <vector>

#include "core/eval/statistics.h"
#include "core/io/tum.h"

namespace camstick::handeye {

struct CameraAgreement {
  std::vector<double> t_s;            ///< stamps (s)
  std::vector<double> translation_m;  ///< |t of T_C1_C2| (m)
  std::vector<double> rotation_rad;   ///< angle of T_C1_C2 (rad)
  Statistics translation;             ///< of translation_m (m)
  Statistics rotation;                ///< of rotation_rad (rad)
  long unmatched = 0;  ///< controller-1 stamps where controller 2 could not be looked up
};

/// TF_cams over the two measured trajectories T_W_H1, T_W_H2 (m) for X_1 = T_H1_C and
/// X_2 = T_H2_C; controller 2 is interpolated when its neighbours are at most
/// max_gap_s (s) apart.
CameraAgreement camera_agreement(const Trajectory& controller_1, const Trajectory& controller_2, const Pose& X_1,
                                 const Pose& X_2, double max_gap_s);

}  // namespace camstick::handeye
