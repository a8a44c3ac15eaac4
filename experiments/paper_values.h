#pragma once
/// The paper's numbers and the catalogue of its tables, figures and sections (Winkel,
/// Nakath, Woelk, Köser, PFG 2023): the one place paper values live. Every experiment
/// cites them from here, every "Table N", "Fig. N" and "Sec. N" in the report is made by
/// ref(), and the report's number check accepts a number as a paper value only if it is
/// in values_json(). Units: mm and deg as the paper prints them, s, Hz, mm/s.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace camstick::experiments::paper {

/// The paper's tables, numbered as printed (order of the \begin{table} environments).
enum class Table {
  kCameraLens = 1,     ///< properties of the camera and lens
  kRealTracking = 2,   ///< tracking analysis of the real system (controller to controller)
  kSimHandEye = 3,     ///< hand-eye calibration on simulated data
  kRealCameras = 4,    ///< real camera-to-camera transform
  kRealOptical = 5,    ///< real camera poses and UKF against the optical camera pose
};

/// The paper's figures, numbered as printed (order of the figure and figure* environments).
enum class Figure {
  kTeaser = 1,
  kTransformations = 2,
  kRoomOverview = 3,
  kCameraStick = 4,
  kCamera = 5,
  kCalibrationTarget = 6,
  kHandEyeOverview = 7,
  kHandEyeSets = 8,
  kRealTrackingDeviation = 9,
  kRealCamerasDeviation = 10,
  kRealOpticalDeviation = 11,
  kUnderwaterExperiment = 12,  ///< (a) the lawn-mower trajectory, (b) its images
  kUnderwaterDataset = 13,     ///< the captured underwater images per illumination
};

/// The sections the report cites.
enum class Section { kUkf, kTrackingAnalysis, kHandEyeAnalysis, kFilterAnalysis, kEvaluation, kUnderwaterDatasets };

struct Reference {
  int number = 0;         ///< as printed (sections: 0, see `text`)
  std::string text;       ///< "Table 3", "Fig. 12", "Sec. 4.2"
  std::string label;      ///< the LaTeX label in the paper's source
  std::string caption;    ///< the caption's opening words (sections: the title)
};

/// The catalogue: every table, every figure, the cited sections.
const std::vector<Reference>& tables();
const std::vector<Reference>& figures();
const std::vector<Reference>& sections();

/// "Table 3", "Fig. 12", "Sec. 4.2".
std::string ref(Table table);
std::string ref(Figure figure);
std::string ref(Section section);

// ---- Table 2 and Sec. 4.1: tracking analysis ----
struct TrackingRow {
  double mean_mm, max_dev_mm, std_mm, mean_deg, max_dev_deg, std_deg;
};
extern const TrackingRow kRealTracking[5];
/// Simulated means of Sec. 4.1 (the simulated table is not printed).
inline constexpr double kSimTrackingMaxDevMm = 4.99, kSimTrackingStdMm = 1.29;
inline constexpr double kSimTrackingMaxDevDeg = 0.5, kSimTrackingStdDeg = 0.13;

// ---- Sec. 4.2: the simulated noise (per axis, on controllers and marker poses) ----
inline constexpr double kNoiseMm = 1.0, kNoiseDeg = 0.1;
/// "20 calibrations" of 50 samples each
inline constexpr int kHandEyeSetCount = 20, kHandEyeSetSize = 50;
/// "improved by a factor of approx. 4 on average by the optimization"
inline constexpr double kHandEyeOptimizationFactor = 4.0;

// ---- Table 3: simulated hand-eye ----
struct HandEyeRow {
  double tf_single, tf_op, c1_single, c1_op, c2_single, c2_op;
};
extern const HandEyeRow kSimHandEyeMm[5];
extern const HandEyeRow kSimHandEyeDeg[5];

// ---- Table 4 and Sec. 4.2: camera-to-camera ----
struct CamerasRow {
  double mean, max_dev, std;
};
extern const CamerasRow kRealCamerasMm[5];
extern const CamerasRow kRealCamerasDeg[5];
inline constexpr double kSimCamerasMeanMm = 3.53, kSimCamerasMeanDeg = 0.21;
inline constexpr double kRealCamerasMeanMm = 6.57, kRealCamerasMeanDeg = 0.29;

// ---- Table 5 and Sec. 4.3: against the optical camera pose; the simulated UKF ----
struct OpticalRow {
  double c1, c2, ukf;
};
extern const OpticalRow kRealOpticalMm[5];
extern const OpticalRow kRealOpticalDeg[5];
inline constexpr double kRealUkfMeanMm = 2.51, kRealUkfMeanDeg = 0.26;
inline constexpr double kSimUkfMm = 2.44, kSimUkfDeg = 0.09;

// ---- Sec. 4.3: synchronisation ----
inline constexpr double kMeanSpeedMmPerS = 56.8, kCameraRateHz = 7.7, kSyncOffsetFraction = 0.1;
inline constexpr double kSyncErrorMm = 0.74, kResidualSyncErrorMm = 0.2;

// ---- Sec. 3.3, Table 1, Sec. 6.1 ----
inline constexpr double kLeverM = 0.9;  ///< camera "about 0.9 m below the controllers"
inline constexpr int kImageWidthPx = 1600, kImageHeightPx = 1200;
inline constexpr int kUnderwaterImagesPerSetting = 2000;  ///< "roughly 2000 images"

/// Mean of a column over the five rows of a table.
template <class Row>
double mean_of(const Row (&rows)[5], double Row::*column) {
  double sum = 0.0;
  for (const Row& r : rows) sum += r.*column;
  return sum / 5.0;
}

/// Every value above (tables, text values and the means the report derives from the
/// tables), as JSON: the report's number check accepts these as paper values.
nlohmann::json values_json();

}  // namespace camstick::experiments::paper
