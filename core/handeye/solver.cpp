#include "core/handeye/solver.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "core/errors.h"
#include "core/handeye/opencv_solvers.h"
#include "core/handeye/solvers.h"

namespace camstick::handeye {

const std::vector<std::string>& solver_names() {
  static const std::vector<std::string> names = {"tsai",           "park",          "daniilidis",
                                                 "opencv_tsai",    "opencv_park",   "opencv_horaud",
                                                 "opencv_andreff", "opencv_daniilidis"};
  return names;
}

bool is_solver(const std::string& name) {
  const auto& names = solver_names();
  return std::find(names.begin(), names.end(), name) != names.end();
}

SolveResult solve_handeye(const std::vector<Pose>& T_W_H, const std::vector<Pose>& T_C_B,
                          const std::string& solver, const MotionCheckOptions& options) {
  if (!is_solver(solver)) {
    throw InputError(fmt::format("hand-eye solver '{}' (expected one of: {})", solver,
                                 fmt::join(solver_names(), ", ")));
  }
  const PairSet pairs = make_motion_pairs(T_W_H, T_C_B, options);
  SolveResult result;
  result.motion = check_motion(pairs, static_cast<long>(T_W_H.size()), options);
  result.pairs_used = static_cast<long>(pairs.pairs.size());
  result.pairs_small_rotation = pairs.small_rotation;
  if (solver == "tsai") {
    result.X = solve_tsai_lenz(pairs.pairs);
  } else if (solver == "park") {
    result.X = solve_park_martin(pairs.pairs);
  } else if (solver == "daniilidis") {
    result.X = solve_daniilidis(pairs.pairs);
  } else {
    static const std::map<std::string, OpenCvMethod> methods = {
        {"opencv_tsai", OpenCvMethod::kTsai},       {"opencv_park", OpenCvMethod::kPark},
        {"opencv_horaud", OpenCvMethod::kHoraud},   {"opencv_andreff", OpenCvMethod::kAndreff},
        {"opencv_daniilidis", OpenCvMethod::kDaniilidis}};
    result.X = solve_opencv(T_W_H, T_C_B, methods.at(solver));
    // OpenCV forms every pair i < j itself; none is dropped.
    const long n = static_cast<long>(T_W_H.size());
    result.pairs_used = n * (n - 1) / 2;
    result.pairs_small_rotation = 0;
  }
  return result;
}

}  // namespace camstick::handeye
