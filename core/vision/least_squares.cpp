#include "core/vision/least_squares.h"

#include <cmath>

namespace camstick::vision {

bool solve_usable(const ceres::Solver::Options& options, ceres::Problem& problem, ceres::Solver::Summary* summary) {
  ceres::Solver::Summary own;
  ceres::Solver::Summary& s = summary ? *summary : own;
  ceres::Solve(options, &problem, &s);
  return s.IsSolutionUsable() || (std::isfinite(s.final_cost) && s.final_cost <= s.initial_cost);
}

}  // namespace camstick::vision
