#pragma once
/// The paper's rigidity analysis (Sec. 4.1, and of the camera poses in Sec. 4.2): the
/// relative transform T_A_B between two frames that are rigidly joined, tracked
/// separately; its distance |t_A_B| and rotation angle over time show the combined
/// tracking error. Note the angle of a rotation near 180 deg folds: angle() is in
/// [0, pi], so noise that would carry it past 180 deg reflects it back below.
#include <map>
#include <string>
#include <vector>

#include "core/eval/statistics.h"
#include "core/io/tum.h"

namespace camstick {

struct RigiditySeries {
  std::vector<double> t_s;           ///< stamps of A used (s)
  std::vector<double> distance_m;    ///< |t_A_B| (m)
  std::vector<double> angle_rad;     ///< rotation angle of R_A_B in [0, pi] (rad)
  std::map<std::string, long> rejected;  ///< samples of A without a partner in B, by reason
};

/// T_A_B = T_W_A^-1 * T_W_B at every stamp of A, with T_W_B interpolated at that stamp
/// when B's neighbours are at most max_gap_s apart (exact stamps need no interpolation).
RigiditySeries rigidity_series(const Trajectory& T_W_A, const Trajectory& T_W_B, double max_gap_s);

struct RigidityStatistics {
  Statistics distance_m;  ///< of |t_A_B| (m)
  Statistics angle_rad;   ///< of the rotation angle (rad)
};

RigidityStatistics rigidity_statistics(const RigiditySeries& series);

}  // namespace camstick
