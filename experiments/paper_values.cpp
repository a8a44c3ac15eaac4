#include "experiments/paper_values.h"

#include <fmt/format.h>

namespace camstick::experiments::paper {

const TrackingRow kRealTracking[5] = {{526.08, 2.51, 0.60, 179.47, 0.49, 0.11},
                                      {525.88, 3.76, 1.33, 179.48, 0.43, 0.11},
                                      {525.89, 4.12, 1.37, 179.47, 0.61, 0.14},
                                      {525.91, 3.86, 0.83, 179.50, 0.45, 0.12},
                                      {525.37, 4.42, 1.49, 179.44, 0.53, 0.14}};

const HandEyeRow kSimHandEyeMm[5] = {{1.88, 0.36, 2.23, 0.25, 2.33, 0.14},
                                     {2.03, 0.46, 2.07, 0.35, 2.18, 0.70},
                                     {2.09, 0.26, 1.65, 0.57, 1.86, 0.33},
                                     {2.20, 0.62, 1.82, 0.73, 2.05, 0.67},
                                     {1.92, 0.26, 2.30, 0.61, 1.93, 0.76}};
const HandEyeRow kSimHandEyeDeg[5] = {{0.11, 0.03, 0.11, 0.03, 0.11, 0.01},
                                      {0.10, 0.01, 0.10, 0.02, 0.12, 0.02},
                                      {0.12, 0.04, 0.11, 0.02, 0.10, 0.04},
                                      {0.09, 0.03, 0.09, 0.04, 0.10, 0.03},
                                      {0.10, 0.03, 0.10, 0.03, 0.10, 0.03}};

const CamerasRow kRealCamerasMm[5] = {
    {5.74, 6.34, 1.51}, {6.73, 14.42, 2.36}, {6.38, 11.06, 2.30}, {5.96, 8.80, 1.73}, {8.05, 7.01, 1.88}};
const CamerasRow kRealCamerasDeg[5] = {
    {0.25, 0.38, 0.09}, {0.29, 0.73, 0.10}, {0.30, 0.50, 0.12}, {0.26, 0.59, 0.08}, {0.37, 0.36, 0.10}};

const OpticalRow kRealOpticalMm[5] = {
    {3.61, 5.49, 3.20}, {3.83, 2.91, 2.01}, {4.78, 2.63, 2.46}, {5.28, 3.31, 2.40}, {6.09, 3.61, 2.47}};
const OpticalRow kRealOpticalDeg[5] = {
    {0.32, 0.38, 0.32}, {0.30, 0.39, 0.33}, {0.23, 0.32, 0.22}, {0.25, 0.30, 0.21}, {0.25, 0.34, 0.23}};

const std::vector<Reference>& tables() {
  static const std::vector<Reference> t = {
      {1, "Table 1", "tab:camLens", "Properties of the Basler camera and lens used"},
      {2, "Table 2", "tab:realTrackingAnalysis",
       "Tracking analysis for the real system based on the transformation between the two controllers"},
      {3, "Table 3", "tab:simulationHandEyeResults", "Hand-Eye calibration analysis based on simulated data"},
      {4, "Table 4", "tab:realHandEyeAnalysis",
       "Camera poses analysis for the real system based on the transformation between the Cameras"},
      {5, "Table 5", "tab:realUkfAnalysis",
       "Camera poses analysis for the real system compared to the optical camera pose"}};
  return t;
}

const std::vector<Reference>& figures() {
  static const std::vector<Reference> f = {
      {1, "Fig. 1", "fig:teaser", "Application in a deep sea AUV scenario"},
      {2, "Fig. 2", "fig:surviveWorld", "Overview of system transformations"},
      {3, "Fig. 3", "fig:roomOverview", "(a) System overview around the tank"},
      {4, "Fig. 4", "fig:camStickVisualization", "(a) Camera stick in the measurement environment"},
      {5, "Fig. 5", "fig:cameraImage", "(a) The camera shown from the front"},
      {6, "Fig. 6", "fig:calibTarget", "(a) The optical target used for the Hand-Eye calibration"},
      {7, "Fig. 7", "fig:handeyeOverview", "Overview of the requirements for Hand-Eye calibration"},
      {8, "Fig. 8", "fig:handeyeSetOverview", "Overview of the transformations for two consecutive data sets"},
      {9, "Fig. 9", "fig:realTrackingAnalysis", "Deviation between the controller poses for distance and rotation"},
      {10, "Fig. 10", "fig:realHandEyeAnalysis", "Deviation between the single camera poses for distance and rotation"},
      {11, "Fig. 11", "fig:realUkfAnalysis",
       "Deviation between the optical determined camera pose and the tracked camera pose after the UKF"},
      {12, "Fig. 12", "fig:underwaterExperiment", "(a) Trajectory of the underwater experiment"},
      {13, "Fig. 13", "fig:uw_dataset", "Captured underwater dataset"}};
  return f;
}

const std::vector<Reference>& sections() {
  static const std::vector<Reference> s = {
      {0, "Sec. 3.8", "", "Unscented Kalman Filter"},
      {0, "Sec. 4.1", "", "Analysis of VR Tracking System"},
      {0, "Sec. 4.2", "", "Analysis of Hand-Eye Calibration"},
      {0, "Sec. 4.3", "", "Analysis of Filtering (UKF)"},
      {0, "Sec. 4", "", "Evaluation"},
      {0, "Sec. 6.1", "", "Future Application: Record Underwater Validation Datasets"}};
  return s;
}

std::string ref(Table table) { return tables().at(static_cast<size_t>(table) - 1).text; }
std::string ref(Figure figure) { return figures().at(static_cast<size_t>(figure) - 1).text; }
std::string ref(Section section) { return sections().at(static_cast<size_t>(section)).text; }

namespace {

template <class Row, class Fields>
nlohmann::json rows_json(const Row (&rows)[5], const Fields& fields) {
  nlohmann::json out = nlohmann::json::array();
  nlohmann::json mean;
  for (int i = 0; i < 5; ++i) {
    nlohmann::json row{{"id", i + 1}};
    for (const auto& [name, member] : fields) row[name] = rows[i].*member;
    out.push_back(row);
  }
  for (const auto& [name, member] : fields) mean[name] = mean_of(rows, member);
  return {{"rows", out}, {"mean", mean}};
}

}  // namespace

nlohmann::json values_json() {
  using TR = TrackingRow;
  using HR = HandEyeRow;
  using CR = CamerasRow;
  using OR = OpticalRow;
  const std::vector<std::pair<std::string, double TR::*>> tracking = {
      {"mean_mm", &TR::mean_mm},   {"max_dev_mm", &TR::max_dev_mm},   {"std_mm", &TR::std_mm},
      {"mean_deg", &TR::mean_deg}, {"max_dev_deg", &TR::max_dev_deg}, {"std_deg", &TR::std_deg}};
  const std::vector<std::pair<std::string, double HR::*>> handeye = {
      {"tf_single", &HR::tf_single}, {"tf_op", &HR::tf_op},         {"c1_single", &HR::c1_single},
      {"c1_op", &HR::c1_op},         {"c2_single", &HR::c2_single}, {"c2_op", &HR::c2_op}};
  const std::vector<std::pair<std::string, double CR::*>> cameras = {
      {"mean", &CR::mean}, {"max_dev", &CR::max_dev}, {"std", &CR::std}};
  const std::vector<std::pair<std::string, double OR::*>> optical = {
      {"c1", &OR::c1}, {"c2", &OR::c2}, {"ukf", &OR::ukf}};
  nlohmann::json j;
  j["publication_year"] = kPublicationYear;
  j["real_tracking"] = rows_json(kRealTracking, tracking);
  j["sim_tracking"] = {{"max_dev_mm", kSimTrackingMaxDevMm},
                       {"std_mm", kSimTrackingStdMm},
                       {"max_dev_deg", kSimTrackingMaxDevDeg},
                       {"std_deg", kSimTrackingStdDeg}};
  j["sim_noise"] = {{"per_axis_mm", kNoiseMm}, {"per_axis_deg", kNoiseDeg}};
  j["handeye_optimization_factor"] = kHandEyeOptimizationFactor;
  j["handeye_sets"] = {{"count", kHandEyeSetCount}, {"size", kHandEyeSetSize}};
  j["sim_handeye_mm"] = rows_json(kSimHandEyeMm, handeye);
  j["sim_handeye_deg"] = rows_json(kSimHandEyeDeg, handeye);
  j["real_cameras_mm"] = rows_json(kRealCamerasMm, cameras);
  j["real_cameras_deg"] = rows_json(kRealCamerasDeg, cameras);
  j["sim_cameras"] = {{"mean_mm", kSimCamerasMeanMm}, {"mean_deg", kSimCamerasMeanDeg}};
  j["real_cameras"] = {{"mean_mm", kRealCamerasMeanMm}, {"mean_deg", kRealCamerasMeanDeg}};
  j["real_optical_mm"] = rows_json(kRealOpticalMm, optical);
  j["real_optical_deg"] = rows_json(kRealOpticalDeg, optical);
  j["real_ukf"] = {{"mean_mm", kRealUkfMeanMm}, {"mean_deg", kRealUkfMeanDeg}};
  j["sim_ukf"] = {{"mean_mm", kSimUkfMm}, {"mean_deg", kSimUkfDeg}};
  j["sync"] = {{"mean_speed_mm_s", kMeanSpeedMmPerS},
               {"camera_rate_hz", kCameraRateHz},
               {"offset_percent_of_frame", 100.0 * kSyncOffsetFraction},
               {"error_mm", kSyncErrorMm},
               {"residual_error_mm", kResidualSyncErrorMm}};
  j["stick"] = {{"lever_m", kLeverM}};
  j["camera"] = {{"width_px", kImageWidthPx}, {"height_px", kImageHeightPx}};
  j["underwater"] = {{"images_per_setting", kUnderwaterImagesPerSetting}};
  return j;
}

}  // namespace camstick::experiments::paper
