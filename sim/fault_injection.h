#pragma once
/// Faults a live filter meets, injected into a measured pose stream (the time-ordered
/// PoseSample stream of Dataset::pose_stream() or of a driver) to test the fusion's fault
/// handling: dropouts, samples delivered out of order or twice, NaNs, rotations built
/// from non-unit quaternions, samples flagged invalid, and jumps. The random faults draw
/// from their own seeded streams (sim/random_streams.h: "fault.<kind>", per device), so a
/// run is a function of the seed. Each function returns the number of samples it changed,
/// added or removed: the count the fusion must report for that fault. `device` 0 means
/// both controllers. Times in s.
#include <cstdint>
#include <vector>

#include "core/geometry/types.h"
#include "core/stream/pose_sample.h"

namespace camstick::sim {

/// Removes the samples of `device` stamped in [t_begin_s, t_end_s).
long inject_dropout(std::vector<PoseSample>& stream, int device, double t_begin_s, double t_end_s);

/// With probability `probability` per eligible position, delivers a sample after its
/// successor (a swap of two neighbours whose stamps differ); swaps never overlap, so each
/// makes exactly one sample arrive out of order.
long inject_reordering(std::vector<PoseSample>& stream, int device, double probability, std::uint64_t seed);

/// With probability `probability`, delivers a sample twice (the copy right after it): a
/// repeated timestamp.
long inject_repeats(std::vector<PoseSample>& stream, int device, double probability, std::uint64_t seed);

/// With probability `probability`, replaces a translation coordinate by NaN.
long inject_nans(std::vector<PoseSample>& stream, int device, double probability, std::uint64_t seed);

/// With probability `probability`, rebuilds the rotation from its quaternion scaled by
/// `norm` (what a driver that does not normalise the quaternion it receives produces).
long inject_non_unit_quaternions(std::vector<PoseSample>& stream, int device, double probability, double norm,
                                 std::uint64_t seed);

/// With probability `probability`, sets valid = false (the source lost tracking).
long inject_invalid_flags(std::vector<PoseSample>& stream, int device, double probability, std::uint64_t seed);

/// The samples of `device` in [t_begin_s, t_end_s) jump by the body-frame offset T_jump:
/// T_W_H <- T_W_H * T_jump (a tracking glitch, or a re-localisation when it lasts).
long inject_jump(std::vector<PoseSample>& stream, int device, double t_begin_s, double t_end_s, const Pose& T_jump);

/// The tracking system's world frame moves by T_jump for the samples of `device` in
/// [t_begin_s, t_end_s): T_W_H <- T_jump * T_W_H (a re-localisation moves both
/// controllers alike, and the camera to T_jump * T_W_C).
long inject_world_jump(std::vector<PoseSample>& stream, int device, double t_begin_s, double t_end_s,
                       const Pose& T_jump);

}  // namespace camstick::sim
