#pragma once
/// A Ceres solve of the vision pipeline (board_pose.cpp, target_refinement.cpp) with the
/// rule that says whether its parameters hold a solution: Ceres' own verdict
/// (IsSolutionUsable), or a FAILURE after convergence to rounding. There Levenberg-Marquardt
/// may shrink its trust region until every step turns invalid and report FAILURE; the
/// parameters then hold the last successful step, which is the solution, and the cost has
/// not risen.
#include <ceres/ceres.h>

namespace camstick::vision {

/// Solves `problem` with `options`; true when its parameters hold a usable solution.
/// `summary` (may be null) receives Ceres' summary.
bool solve_usable(const ceres::Solver::Options& options, ceres::Problem& problem,
                  ceres::Solver::Summary* summary = nullptr);

}  // namespace camstick::vision
