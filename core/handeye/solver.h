#pragma once
/// One hand-eye calibration of one controller: validate the samples, form the motion
/// pairs, drop the small rotations, check for degeneracy, then solve A X = X B with the
/// named solver. Solvers, by name:
///   tsai, park, daniilidis                    written in camstick (solvers.h)
///   opencv_tsai, opencv_park, opencv_horaud,  OpenCV 4.6 cv::calibrateHandEye
///   opencv_andreff, opencv_daniilidis         (opencv_solvers.h)
#include <string>
#include <vector>

#include "core/handeye/degeneracy.h"

namespace camstick::handeye {

/// Every solver name, in the order above.
const std::vector<std::string>& solver_names();
/// True for a name of solver_names().
bool is_solver(const std::string& name);

struct SolveResult {
  Pose X = Pose::Identity();  ///< T_H_C (m)
  long pairs_used = 0;        ///< motion pairs the solver used
  long pairs_small_rotation = 0;  ///< pairs dropped below min_pair_rotation_deg
  MotionSummary motion;
};

/// Calibrates X = T_H_C from controller poses T_W_H and target poses T_C_B (one each
/// per sample, m). InputError for an unknown solver or bad poses; DegenerateInputError
/// when the motion cannot determine X.
SolveResult solve_handeye(const std::vector<Pose>& T_W_H, const std::vector<Pose>& T_C_B,
                          const std::string& solver, const MotionCheckOptions& options);

}  // namespace camstick::handeye
