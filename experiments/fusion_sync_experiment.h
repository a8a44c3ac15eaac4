#pragma once
/// E6, time synchronisation (the paper's Sec. 4.3), as a run step and a report step. The
/// run step measures the position error an offset between the image stamps and the
/// tracking causes on the square datasets, from the simulated motion and through the
/// fusion, and estimates injected offsets from calibration recordings (core/sync); the
/// report step sets the numbers beside the paper's calculation.
#include <string>
#include <vector>

#include "experiments/common.h"
#include "experiments/experiment.h"

namespace camstick::experiments {

/// One offset estimate of E6 on a paper_handeye dataset with an injected image-stamp
/// offset: injected and estimated offset, its error, the estimator's standard error and
/// the a priori one (all s), the images used, the rotation residual (rad) and the error
/// of the hand-eye rotation estimated with it (deg).
struct OffsetEstimateRow {
  int dataset = 0;  ///< paper_handeye dataset, from 1
  double injected_offset_s = 0, estimated_offset_s = 0, error_s = 0, std_s = 0, predicted_std_s = 0;
  long images = 0;
  double residual_rms_rad = 0;
  double hand_eye_rotation_error_deg = 0;
};

/// One square dataset of E6 with the image stamps offset by the paper's fraction of a
/// frame interval: the stick's and the camera's mean speed (m/s), the camera's mean true
/// displacement over the offset and over 1, 2 and 3 ms (m), and the fused mean error
/// without the offset, with it and with the stamps corrected by the estimate (m). SI
/// units: the report converts, after averaging, as the table always has.
struct SyncEffectRow {
  int id = 0;  ///< dataset number, from 1
  double stick_speed_m_s = 0, camera_speed_m_s = 0;
  double position_error_m = 0;
  double position_error_1ms_m = 0, position_error_2ms_m = 0, position_error_3ms_m = 0;
  double fused_no_offset_m = 0, fused_with_offset_m = 0, fused_corrected_m = 0;
};

/// What E6 measured: the facts of both scenarios, the frame interval and the offset
/// applied on the square (s), the camera's lever below controller 1 (m), the offset
/// estimated for the paper's 10 % row that corrects the stamps (s), the RMS of
/// error / std over the estimates, and the rows of both parts.
struct FusionSyncResult {
  ScenarioFacts square, handeye;
  double frame_interval_s = 0, offset_s = 0, lever_m = 0;
  double correction_s = 0;
  double offset_estimation_z_rms = 0;
  std::vector<OffsetEstimateRow> offset_estimation;
  std::vector<SyncEffectRow> datasets;
};

FusionSyncResult run_fusion_sync(const ReproduceOptions& options);

/// E6's JSON and Markdown from `result` alone.
ExperimentResult report_fusion_sync(const FusionSyncResult& result);

}  // namespace camstick::experiments
