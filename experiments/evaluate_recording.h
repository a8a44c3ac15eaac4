#pragma once
/// `camstick evaluate`: the paper's real-data analysis on any recording, no truth needed.
///   Rigidity (the paper's Table 2): T_H1_H2 = T_W_H1^-1 T_W_H2 at every controller-1
///     stamp; mean, max deviation and std of its distance (m) and angle (rad).
///   Camera agreement (Table 4): T_C1_C2 of the camera poses through X_1 and X_2 of the
///     calibration file.
///   Optical against tracked (Table 5): at every image with a T_C_B (vision/
///     target_in_camera.tum) the optical camera pose T_W_B T_C_B^-1, with T_W_B from the
///     calibration file (or, when it has none, estimated from the chain of every image as
///     E5 does, experiments/chain_analysis.h), against T_W_Hk X_k of each controller (interpolated at the
///     image stamp, as the calibration samples are) and against the fused pose of a
///     filter (default: the best causal one).
/// With a camera truth (a simulated dataset, or an import that brought one) it adds the
/// errors of the tracked, fused and optical camera poses against the true camera pose at
/// the images. Without a calibration only Table 2 is computed (it needs none); the
/// tables that need one are left out, and left_out says why. The same core functions as
/// the experiments E1 (rigidity), E3 (camera agreement) and E5 (optical vs tracked).
/// Lengths in m, angles in rad, times in s; the report converts to mm and deg.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/eval/error_correlation.h"
#include "core/eval/rigidity.h"
#include "core/eval/statistics.h"
#include "core/fusion/options.h"
#include "core/handeye/camera_agreement.h"
#include "core/handeye/sample.h"
#include "core/io/calibration_file.h"
#include "core/io/dataset.h"
#include "core/io/output_ownership.h"

namespace camstick::experiments {

/// Errors of one camera-pose source against a reference, per compared pose.
struct PoseErrorSeries {
  std::vector<double> t_s;            ///< stamps (s)
  std::vector<double> translation_m;  ///< |t_est - t_ref| (m)
  std::vector<double> rotation_rad;   ///< angle of R_ref^T R_est (rad)
  Statistics translation, rotation;   ///< of the two series
  void add(double t_s, double translation_m, double rotation_rad);
  void finish();  ///< computes the statistics
};

struct EvaluateSettings {
  std::string filter;  ///< fused column's filter (filter_registry.h); empty = the best causal one
  /// Largest gap between the neighbours of a looked-up controller pose for the rigidity
  /// analysis (s); 0 = 1.5 tracking periods, as E1 uses: the period of the dataset's
  /// rates.tracking_hz, or, when it states none (imports), of the median interval
  /// between controller 1's stamps.
  double rigidity_max_gap_s = 0.0;
};

struct RecordingEvaluation {
  std::string dataset;               ///< directory evaluated
  std::string filter;                ///< fused column's filter
  double tracking_hz = 0.0;          ///< the tracking rate used (Hz)
  std::string tracking_rate_source;  ///< "dataset.yaml rates.tracking_hz", "median interval of ..."
  double rigidity_max_gap_s = 0.0;   ///< the gap used (s)
  std::string rigidity_gap_source;   ///< "1.5 tracking periods" or "given"
  bool has_calibration = false;      ///< Tables 4 and 5 (and the fused and truth columns) computed
  /// The parts not computed, with the reason (e.g. "Table 4" -> "needs a hand-eye calibration").
  std::map<std::string, std::string> left_out;
  // Table 2
  RigiditySeries rigidity_series;
  RigidityStatistics rigidity;
  /// The tracker error's correlation in time, from the rigidity distance
  /// (core/eval/error_correlation.h): eskf-gm's correlation_time_s and white_fraction.
  ErrorCorrelation tracker_error;
  // Table 4
  handeye::CameraAgreement agreement;
  // Table 5: optical T_W_B T_C_B^-1 against controller 1, controller 2 and fused.
  handeye::SampleSet samples;  ///< the images compared (and those rejected, by reason)
  PoseErrorSeries optical_vs_camera[2];
  PoseErrorSeries optical_vs_fused;
  long fused_invalid_at_images = 0;             ///< samples where the fused pose was not valid
  std::map<std::string, long> fusion_rejected;  ///< samples the fusion refused, by reason
  bool has_target_pose = false;                 ///< a T_W_B was available (else no Table 5)
  /// "calibration file" or "chain" (estimated from the images' chain poses, as E5).
  std::string target_pose_source;
  // With truth: errors against the true camera pose at the compared images.
  bool has_truth = false;
  PoseErrorSeries truth_vs_camera[2], truth_vs_fused, truth_vs_optical;
  /// The fused trajectory at every tracking stamp (valid estimates) against the truth.
  PoseErrorSeries truth_vs_fused_tracking;
};

/// Evaluates `dataset` with `calibration` (none: Table 2 only); `fusion` and
/// `sample_options` are the fusion and calibration-sample options (those of the
/// dataset's scenario for a simulated one). InputError when a controller has fewer than
/// two samples.
RecordingEvaluation evaluate_recording(const Dataset& dataset, const std::optional<CalibrationFile>& calibration,
                                       const fusion::FusionOptions& fusion,
                                       const handeye::SampleOptions& sample_options, const EvaluateSettings& settings);

/// The JSON summary (mm and deg, keys with unit suffixes).
std::string evaluation_json(const RecordingEvaluation& evaluation);
/// The Markdown summary, naming the figures it shows.
std::string evaluation_markdown(const RecordingEvaluation& evaluation, const std::vector<std::string>& figures,
                                const std::string& command_line);

/// What the evaluation's output set may replace (`inputs`: dataset directory, calibration
/// file): its earlier set, outside the inputs but for the dataset's own `evaluation/`
/// (the default). Check it with io::check_output_directory before the work.
io::OutputRules evaluation_output_rules(const std::vector<std::filesystem::path>& inputs);

/// Writes evaluation.md, evaluation.json and (when `figures`) the deviation-over-time
/// figures with their CSV data into `out_dir` as one output set (core/io/output_set.h),
/// naming `inputs` (dataset directory, calibration file) in its manifest.
void write_evaluation(const std::filesystem::path& out_dir, const RecordingEvaluation& evaluation, bool figures,
                      const std::string& command_line, const std::vector<std::filesystem::path>& inputs = {});

}  // namespace camstick::experiments
