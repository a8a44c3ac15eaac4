#pragma once
/// The paper's hand-eye numbers (Winkel et al. 2023, Sec. 4.2 and 4.3), for the E2, E3
/// and E5 reports: the simulated hand-eye table (Table 4), the real camera-pose table
/// (Table 5) with its simulated mean, and the real optical-vs-tracked table (Table 6).
namespace camstick::experiments::paper {

/// One row of the simulated hand-eye table: epsilon_TF (mean of 20 singles, after the
/// optimization), epsilon_C1 and epsilon_C2 likewise; mm in `_mm`, degrees in `_deg`.
struct HandEyeRow {
  double tf_single, tf_op, c1_single, c1_op, c2_single, c2_op;
};
inline constexpr HandEyeRow kHandEyeSimMm[5] = {{1.88, 0.36, 2.23, 0.25, 2.33, 0.14},
                                                {2.03, 0.46, 2.07, 0.35, 2.18, 0.70},
                                                {2.09, 0.26, 1.65, 0.57, 1.86, 0.33},
                                                {2.20, 0.62, 1.82, 0.73, 2.05, 0.67},
                                                {1.92, 0.26, 2.30, 0.61, 1.93, 0.76}};
inline constexpr HandEyeRow kHandEyeSimDeg[5] = {{0.11, 0.03, 0.11, 0.03, 0.11, 0.01},
                                                 {0.10, 0.01, 0.10, 0.02, 0.12, 0.02},
                                                 {0.12, 0.04, 0.11, 0.02, 0.10, 0.04},
                                                 {0.09, 0.03, 0.09, 0.04, 0.10, 0.03},
                                                 {0.10, 0.03, 0.10, 0.03, 0.10, 0.03}};

/// Real camera-pose table: mean of |TF_Cams|, epsilon_max, sigma (mm, then deg).
struct CamsRow {
  double mean, max, std;
};
inline constexpr CamsRow kCamsRealMm[5] = {
    {5.74, 6.34, 1.51}, {6.73, 14.42, 2.36}, {6.38, 11.06, 2.30}, {5.96, 8.80, 1.73}, {8.05, 7.01, 1.88}};
inline constexpr CamsRow kCamsRealDeg[5] = {
    {0.25, 0.38, 0.09}, {0.29, 0.73, 0.10}, {0.30, 0.50, 0.12}, {0.26, 0.59, 0.08}, {0.37, 0.36, 0.10}};
/// The simulated mean of |TF_Cams| (text of Sec. 4.2) and the real mean over its table.
inline constexpr double kCamsSimMeanMm = 3.53, kCamsSimMeanDeg = 0.21;
inline constexpr double kCamsRealMeanMm = 6.57, kCamsRealMeanDeg = 0.29;

/// Real optical-vs-tracked table: mean deviation of camera pose through controller 1,
/// controller 2 and the UKF from the optical camera pose (mm, then deg).
struct OpticalRow {
  double c1, c2, ukf;
};
inline constexpr OpticalRow kOpticalRealMm[5] = {
    {3.61, 5.49, 3.20}, {3.83, 2.91, 2.01}, {4.78, 2.63, 2.46}, {5.28, 3.31, 2.40}, {6.09, 3.61, 2.47}};
inline constexpr OpticalRow kOpticalRealDeg[5] = {
    {0.32, 0.38, 0.32}, {0.30, 0.39, 0.33}, {0.23, 0.32, 0.22}, {0.25, 0.30, 0.21}, {0.25, 0.34, 0.23}};

}  // namespace camstick::experiments::paper
