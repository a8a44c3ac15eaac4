#include "core/units.h"
#include "core/handeye/motion_pairs.h"

#include <fmt/format.h>

#include <cmath>

#include "core/errors.h"
#include "core/geometry/se3.h"
#include "core/geometry/so3.h"

namespace camstick::handeye {
namespace {

constexpr double kDegToRad = units::kRadPerDeg;

void check_range(const char* field, double value, double min, double max) {
  if (!(value >= min && value <= max)) {
    throw InputError(fmt::format("calibration.{} = {} (expected a value in [{}, {}])", field, value, min, max));
  }
}

void check_pose(const Pose& T, const char* name, size_t index) {
  if (!T.matrix().allFinite()) {
    throw InputError(fmt::format("hand-eye sample {}: {} has non-finite entries (expected a finite pose)",
                                 index, name));
  }
  if (!se3::is_valid(T, 1e-6)) {
    throw InputError(fmt::format("hand-eye sample {}: {} rotation is not orthonormal (expected a rotation matrix)",
                                 index, name));
  }
}

}  // namespace

void MotionCheckOptions::validate() const {
  if (min_samples < 3) {
    throw InputError(fmt::format("calibration.min_samples = {} (expected at least 3: two motion pairs)",
                                 min_samples));
  }
  check_range("min_pair_rotation_deg", min_pair_rotation_deg, 0.0, 90.0);
  check_range("min_rotation_deg", min_rotation_deg, 0.0, 180.0);
  check_range("min_axis_spread_deg", min_axis_spread_deg, 0.0, 45.0);
}

PairSet make_motion_pairs(const std::vector<Pose>& T_W_H, const std::vector<Pose>& T_C_B,
                          const MotionCheckOptions& options) {
  options.validate();
  if (T_W_H.size() != T_C_B.size()) {
    throw InputError(fmt::format("hand-eye input: {} controller poses but {} target poses (expected one of each "
                                 "per sample)",
                                 T_W_H.size(), T_C_B.size()));
  }
  for (size_t k = 0; k < T_W_H.size(); ++k) {
    check_pose(T_W_H[k], "T_W_H", k);
    check_pose(T_C_B[k], "T_C_B", k);
  }
  PairSet out;
  const double min_rotation_rad = options.min_pair_rotation_deg * kDegToRad;
  const int n = static_cast<int>(T_W_H.size());
  for (int i = 0; i < n; ++i) {
    const int last = options.pair_selection == PairSelection::kAll ? n : std::min(n, i + 2);
    for (int j = i + 1; j < last; ++j) {
      MotionPair pair;
      pair.A = T_W_H[j].inverse() * T_W_H[i];
      pair.B = T_C_B[j] * T_C_B[i].inverse();
      pair.i = i;
      pair.j = j;
      const double angle = so3::angle(pair.A.linear());
      out.max_rotation_rad = std::max(out.max_rotation_rad, angle);
      if (angle < min_rotation_rad) {
        ++out.small_rotation;
        continue;
      }
      out.pairs.push_back(pair);
    }
  }
  return out;
}

}  // namespace camstick::handeye
