#pragma once
/// The paper's calibration procedure (Winkel et al. 2023, Sec. 3.4) for both
/// controllers from one set of samples: N sets of M samples (default 20 x 50), one
/// single calibration per set and controller (the same sets, so the same images, for
/// both), then the combination of the N singles per controller (combination.h). After
/// it, optionally, the joint refinement of X_1, X_2 and T_W_B over all samples
/// (joint_refinement.h), started from the combination.
///
/// Set selection (the paper does not say how it formed its sets):
///   interleaved  set k holds the samples at positions j N + k (j < M) of an even spread
///                of N M samples over the whole recording, so every set sees the whole
///                motion and the sets are disjoint and independent (default);
///   contiguous   set k is a block of M consecutive samples (a short stretch of motion);
///   random       a seeded random partition of N M samples.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/handeye/combination.h"
#include "core/handeye/joint_refinement.h"
#include "core/handeye/motion_pairs.h"
#include "core/handeye/sample.h"

namespace camstick::handeye {

enum class SetSelection { kInterleaved, kContiguous, kRandom };

struct CalibrationOptions {
  /// See solver.h. Park-Martin by default: Tsai-Lenz's tan(theta/2) parametrisation is
  /// singular when X rotates by 180 deg, which a camera turned against a controller does.
  std::string solver = "park";
  int set_count = 20;           ///< N
  int set_size = 50;            ///< M
  SetSelection set_selection = SetSelection::kInterleaved;
  std::uint64_t selection_seed = 1;  ///< for SetSelection::kRandom
  bool joint_refinement = true;
  SampleOptions samples;
  MotionCheckOptions motion;
  JointOptions joint;
  /// Throws InputError naming the field when a value is out of range.
  void validate() const;
};

/// Name of a selection as written in YAML ("interleaved", ...).
std::string to_string(SetSelection selection);

/// Results of one controller.
struct ControllerCalibration {
  std::vector<Pose> singles;   ///< X = T_Hk_C of each set (m)
  CombinedPose combined;       ///< their combination
  long pairs_used = 0;         ///< motion pairs over all sets
  long pairs_small_rotation = 0;  ///< pairs dropped over all sets
};

struct HandEyeCalibration {
  CalibrationOptions options;
  std::vector<std::vector<int>> sets;          ///< sample indices of each set
  std::array<ControllerCalibration, 2> controllers;  ///< [0] = controller 1
  std::optional<JointResult> joint;
  long samples = 0;  ///< samples given (all enter the joint refinement)
  /// Fewer samples than N M: the sets were drawn at random and overlap (select_sets).
  bool overlapping_sets = false;

  /// The final X_k (k = 1, 2): the joint refinement when run, else the combination.
  Pose X(int controller) const;
};

/// Whether `sample_count` samples are too few for N disjoint sets of M.
bool sets_overlap(long sample_count, const CalibrationOptions& options);

/// Sample indices of each set for `sample_count` samples: N disjoint sets chosen by
/// set_selection, or, with fewer than N M samples, N sets of M distinct samples drawn at
/// random (selection_seed) that overlap. InputError when there are fewer than M samples.
std::vector<std::vector<int>> select_sets(long sample_count, const CalibrationOptions& options);

/// Runs the procedure. DegenerateInputError (naming the set and controller) when a set's
/// motion cannot determine X.
HandEyeCalibration calibrate(const std::vector<HandEyeSample>& samples, const CalibrationOptions& options);

}  // namespace camstick::handeye
