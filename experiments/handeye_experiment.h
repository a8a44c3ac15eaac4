#pragma once
/// The hand-eye experiments (the paper's Sec. 4.2 and the chain of Sec. 4.3): E2, the
/// simulated hand-eye table; E3, the agreement of the two propagated camera poses over
/// the square datasets; E5, the target in the world through the chain of transforms and
/// the optical against the tracked camera pose. This header exposes the E2 table of one
/// dataset, so that a rendered-vision mode can run it on detected T_C_B instead of the
/// oracle's, and the calibration of a paper_handeye dataset that E3 and E5 reuse.
///
/// Reading of the paper's table (Sec. 4.2), used for the keys below:
/// - epsilon_TF ("the average rigid transformation between the camera poses"): for each
///   calibration k, the transform between the camera poses through controller 1 and
///   controller 2, T_C1_C2 = X_1k^-1 T_H1_H2 X_2k with the true T_H1_H2 (identity for a
///   perfect calibration); its translation norm and angle, averaged over the 20 singles
///   (keys handeye_single_*), and for the combined and the jointly refined pair.
/// - epsilon_Ci ("deviation of the individual camera poses from the ground truth"): the
///   camera pose through controller i, T_W_Hi X_ik with the true T_W_Hi, against the
///   true T_W_C; with the true controller pose this equals the error of X_ik against the
///   true X_i (translation norm and angle) exactly (keys camera{1,2}_*).
#include <map>
#include <memory>
#include <string>

#include "core/handeye/procedure.h"
#include "core/handeye/sample.h"
#include "core/io/dataset.h"
#include "experiments/experiment.h"

namespace camstick::experiments {

/// Errors of one dataset's calibration (m, rad).
struct HandEyeTable {
  long samples = 0;  ///< usable samples
  std::map<std::string, long> rejected;  ///< samples rejected by reason
  int sets = 0, set_size = 0;
  double handeye_single_m = 0, handeye_single_rad = 0;      ///< mean epsilon_TF of the singles
  double handeye_combined_m = 0, handeye_combined_rad = 0;  ///< epsilon_TF of the combination
  double handeye_joint_m = 0, handeye_joint_rad = 0;        ///< epsilon_TF of the joint refinement
  double camera_single_m[2] = {0, 0}, camera_single_rad[2] = {0, 0};      ///< mean epsilon_Ci of the singles
  double camera_combined_m[2] = {0, 0}, camera_combined_rad[2] = {0, 0};  ///< epsilon_Ci, combined
  double camera_joint_m[2] = {0, 0}, camera_joint_rad[2] = {0, 0};        ///< epsilon_Ci, joint
  double target_joint_m = 0, target_joint_rad = 0;  ///< T_W_B of the joint refinement vs truth
  /// Predicted 1-sigma of the joint X_i (the covariance's translation and rotation RMS
  /// per axis, m and rad), to set beside the errors.
  double joint_sigma_m[2] = {0, 0}, joint_sigma_rad[2] = {0, 0};
  double joint_chi2_per_dof = 0;
  std::shared_ptr<const handeye::HandEyeCalibration> calibration;
};

/// The settings of the calibration procedure that a report cites: the solver's name and
/// the N sets of M samples it combines.
struct ProcedureFacts {
  std::string solver;
  int set_count = 0, set_size = 0;  ///< N, M
};

/// Builds the samples of `measured` (its T_C_B whatever produced it), runs the
/// calibration procedure with `options` and scores it against `truth`.
HandEyeTable run_handeye_table(const Dataset& measured, const DatasetTruth& truth,
                               const handeye::CalibrationOptions& options);

/// `table` without the calibration behind it: the numbers a report step needs.
HandEyeTable numbers_only(HandEyeTable table);

/// The calibration options of a scenario's `calibration:` section; when the dataset has
/// fewer than N M usable samples (a shortened run), N is lowered to samples / M (at
/// least 2, then M is lowered to samples / 2), and the returned options say so.
handeye::CalibrationOptions fit_options_to_samples(handeye::CalibrationOptions options, long samples);

/// E2's table of dataset `index` of paper_handeye.yaml under `options` (seed, durations,
/// overrides), computed once per reproduce run (options.cache) and shared by E2, E3, E5
/// and E2R.
std::shared_ptr<const HandEyeTable> paper_handeye_table(const ReproduceOptions& options, int index);

}  // namespace camstick::experiments
