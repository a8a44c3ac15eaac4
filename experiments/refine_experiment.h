#pragma once
/// E10, the calibration refined from the recording itself (`camstick refine`,
/// core/handeye/recording_refinement.h), as a run step and a report step. On the `vive-real`
/// tracker with the target in view for part of the run (scenarios/vive_real_refine.yaml),
/// every dataset starts from its true X_1, X_2 moved by the error the paper's real tables
/// imply (table4_perturbation) and from a time offset of 0 (the truth: 13 ms); refine
/// estimates X_1, X_2, T_W_B and the offset, and the fusion (the scenario's eskf-gm)
/// gives the camera at the images with the start, the refined and the true calibration.
/// Two cases: the square's rotations (+-5/5/10 deg, as vive_real_square.yaml) and the
/// calibration motion's (+-20 deg about three axes, paper_handeye.yaml's amplitude).
#include <string>
#include <vector>

#include "experiments/common.h"
#include "experiments/experiment.h"

namespace camstick::experiments {

/// E|x| for x ~ N(mu, s^2 I_3) with |mu| = b (the mean of a noncentral chi with 3 degrees of
/// freedom): s [sqrt(2/pi) exp(-l^2/2) + (l + 1/l) erf(l/sqrt(2))], l = b / s; 2 s sqrt(2/pi)
/// at b = 0. Units of b and s.
double mean_norm_3d(double b, double s);

/// The start calibration's error as the paper's real tables imply it. The camera-to-camera
/// transform through the two controllers, X_1^-1 T_H1_H2 X_2, deviates by the tracker's
/// error alone in the paper's simulation (Table 4's simulated mean, 3.53 mm, 0.21 deg) and
/// by that and the calibration's in the real system (6.57 mm, 0.29 deg). With X_k moved by
/// delta_k = [rho_k; phi_k] (body frame of C) the transform is exp(delta_2 - delta_1) times
/// the tracker's deviation n, taken as isotropic Gaussian with E|n| the simulated mean; the
/// real mean is then E|b + n| with b = |delta_2 - delta_1| (mean_norm_3d), solved for b,
/// for translation and rotation. Each controller's delta_k has magnitude b / sqrt(2), the
/// two at right angles (independent errors of equal size at their expected angle of
/// neither adding nor cancelling), directions drawn per dataset.
struct Table4Perturbation {
  double sim_mean_mm = 0, real_mean_mm = 0, sim_mean_deg = 0, real_mean_deg = 0;  ///< the paper's
  double tracker_sigma_mm = 0, tracker_sigma_deg = 0;  ///< per axis of n: E|n| / (2 sqrt(2/pi))
  double relative_mm = 0, relative_deg = 0;            ///< b
  double per_controller_mm = 0, per_controller_deg = 0;  ///< b / sqrt(2)
};
Table4Perturbation table4_perturbation();

struct RefineCase {
  std::string key;    ///< "square", "rotating"
  std::string label;
  std::vector<double> rotation_amplitude_deg;  ///< of the square's attitude
};

/// One dataset of one case. Errors are against the truth: translation (mm) and rotation
/// (deg) of the start ("start") and of refine's result ("refined").
struct RefineRow {
  std::string case_key;
  int dataset = 0;
  double duration_s = 0;
  long images = 0, target_views = 0;
  double x1_start_mm = 0, x1_start_deg = 0, x1_refined_mm = 0, x1_refined_deg = 0;
  double x2_start_mm = 0, x2_start_deg = 0, x2_refined_mm = 0, x2_refined_deg = 0;
  /// |delta_2 - delta_1|: the part of the calibration error the camera-to-camera deviation
  /// (Table 4) sees, and |(delta_1 + delta_2) / 2|, the part it does not (mm, deg).
  double relative_start_mm = 0, relative_refined_mm = 0, relative_start_deg = 0, relative_refined_deg = 0;
  double common_start_mm = 0, common_refined_mm = 0, common_start_deg = 0, common_refined_deg = 0;
  /// T_W_B through the start calibration (the mean over the views of T_W_C T_C_B), refined.
  double target_start_mm = 0, target_start_deg = 0, target_refined_mm = 0, target_refined_deg = 0;
  double offset_true_ms = 0, offset_start_ms = 0, offset_refined_ms = 0, offset_sigma_ms = 0;
  /// e^T C^-1 e of each refined X_k's 6-vector against the truth.
  double x1_nees = 0, x2_nees = 0;
  /// E|e| of each refined X_k's translation from its covariance (mm).
  double x1_predicted_mm = 0, x2_predicted_mm = 0;
  /// What the refined covariance expects (errors drawn from the joint covariance of X_1, X_2):
  /// the probability that both translation errors are at most half the start's, and that
  /// both 6-vectors lie within the 2-sigma region.
  double expected_halved = 0, expected_within_two_sigma = 0;
  /// The fused camera at the images (eskf-gm; mean over valid estimates) with the true, the
  /// start and the refined calibration and time offset (mm, deg), and the valid counts.
  double fused_true_mm = 0, fused_start_mm = 0, fused_refined_mm = 0;
  double fused_true_deg = 0, fused_start_deg = 0, fused_refined_deg = 0;
  long fused_true_valid = 0, fused_start_valid = 0, fused_refined_valid = 0;
  double chi2_per_dof = 0;
  int iterations = 0;
  bool converged = false;
  long left_out = 0, gated = 0;  ///< everything refine left out, and of it the gated
};

struct RefineExperimentResult {
  Table4Perturbation perturbation;
  std::vector<RefineCase> cases;
  std::vector<RefineRow> rows;
  std::string filter;            ///< the fusion's filter
  double two_sigma_nees = 0;     ///< chi-square(6) at P(|z| <= 2) = 0.9545: 12.85
  double time_offset_ms = 0;     ///< the scenario's true camera time offset
  std::vector<std::string> scenario_files;
};

RefineExperimentResult run_refine_experiment(const ReproduceOptions& options);

/// E10's JSON and Markdown from `result` alone.
ExperimentResult report_refine_experiment(const RefineExperimentResult& result);

}  // namespace camstick::experiments
