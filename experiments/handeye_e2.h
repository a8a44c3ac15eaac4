#pragma once
/// E2, the paper's simulated hand-eye table (Sec. 4.2, Table 4), as a run step and a
/// report step. The run step calibrates every paper_handeye dataset (N singles, their
/// Ceres combination, the joint refinement) and, on dataset 1, every solver, the set
/// selections and the calibration motion's amplitude; the report step sets the errors
/// beside the paper's table and explains the differences.
#include <string>
#include <vector>

#include "experiments/common.h"
#include "experiments/experiment.h"
#include "experiments/handeye_experiment.h"

namespace camstick::experiments {

/// One variant of the procedure on dataset 1 (a solver, a set selection, a motion
/// amplitude; joint refinement off): its table label, and its errors (HandEyeTable, m and
/// rad) or why the calibration rejected it.
struct HandEyeVariant {
  std::string label;
  bool ok = false;
  std::string error;   ///< when !ok
  HandEyeTable table;  ///< when ok; its numbers only (no calibration)
};

/// What E2 measured: the scenario's facts, the configured procedure (solver, set
/// selection, the joint refinement's robust loss), the target-pose noise per axis (mm,
/// deg), one HandEyeTable per dataset (m, rad; numbers only), and on dataset 1 the
/// solver, set-selection and amplitude variants (the amplitudes in deg, beside the
/// scenario's own), the rotation angles of the true X_1, X_2 and T_H1_H2 (deg) and the
/// tracker noise carried to the camera through X_1 (E|x|, mm; 0 without Gaussian noise).
struct HandEyeE2Result {
  ScenarioFacts scenario;
  std::string solver, set_selection, robust_loss;
  double vision_noise_mm = 0, vision_noise_deg = 0;
  std::vector<HandEyeTable> datasets;
  std::vector<HandEyeVariant> solvers;
  std::string base_set_selection;       ///< of the variants (fitted to dataset 1's samples)
  HandEyeVariant scenario_selection;    ///< the variants' own set selection
  HandEyeVariant contiguous_selection, random_selection;
  std::vector<double> amplitudes_deg;
  std::vector<HandEyeVariant> amplitudes;  ///< one per amplitudes_deg
  double scenario_amplitude_deg = 0;       ///< the motion's azimuth amplitude (0 when unset)
  double x1_angle_deg = 0, x2_angle_deg = 0, controllers_angle_deg = 0;
  double tracker_at_camera_mm = 0;
};

HandEyeE2Result run_handeye_e2(const ReproduceOptions& options);

/// E2's JSON and Markdown from `result` alone.
ExperimentResult report_handeye_e2(const HandEyeE2Result& result);

}  // namespace camstick::experiments
