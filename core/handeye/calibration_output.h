#pragma once
/// What a calibration run hands on: the calibration file of docs/files.md (written through
/// io::format_calibration, so readers see exactly that format) followed by a `summary`
/// mapping (solver, sets, motion pairs, spreads, joint refinement fit, camera
/// agreement), and the same summary as text for the terminal. Lengths are written in
/// metres in the calibration file's keys and in mm / deg in the summary, as the keys say.
#include <filesystem>
#include <optional>
#include <string>

#include "core/handeye/camera_agreement.h"
#include "core/handeye/procedure.h"
#include "core/handeye/sample.h"
#include "core/io/calibration_file.h"

namespace camstick::handeye {

/// The calibration file's content: final X_1, X_2 (joint refinement when run, else the
/// combination), T_W_B and covariances when available, samples used and rejected by
/// reason (sample rejections of `samples`, plus samples in no set when the joint
/// refinement did not run).
CalibrationFile to_calibration_file(const HandEyeCalibration& calibration, const SampleSet& samples);

/// The file text: io::format_calibration(to_calibration_file(...)) and the summary.
std::string format_handeye_file(const HandEyeCalibration& calibration, const SampleSet& samples,
                                const std::optional<CameraAgreement>& agreement);

/// Writes `first_line` (a YAML comment: io::written_by_line of the command, by which a
/// later run knows the file is its own to replace) and format_handeye_file atomically.
void write_handeye_file(const std::filesystem::path& path, const std::string& first_line,
                        const HandEyeCalibration& calibration, const SampleSet& samples,
                        const std::optional<CameraAgreement>& agreement);

/// A human-readable summary (several lines) of the same.
std::string summary_text(const HandEyeCalibration& calibration, const SampleSet& samples,
                         const std::optional<CameraAgreement>& agreement);

}  // namespace camstick::handeye
