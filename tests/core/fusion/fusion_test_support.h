#pragma once
// Short simulated runs of the paper scenario for the fusion tests, and the closed-form
// numbers their tolerances come from.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/fusion/fusion_yaml.h"
#include "core/fusion/rts_smoother.h"
#include "core/geometry/pose_ops.h"
#include "sim/simulator.h"

namespace camstick::testing {

inline sim::Scenario paper_square(double duration_s) {
  sim::Scenario s = sim::load_scenario(std::string(CAMSTICK_SOURCE_DIR) + "/scenarios/paper_square.yaml");
  for (double& d : s.durations_s) d = std::min(d, duration_s);
  return s;
}

inline fusion::FusionOptions fusion_options_of(const sim::Scenario& s) { return s.fusion_options; }

inline std::vector<double> stamps_of(const Trajectory& trajectory) {
  std::vector<double> t;
  for (const StampedPose& s : trajectory) t.push_back(s.t_s);
  return t;
}

/// Translation errors (m) of the valid estimates against the truth at the same index.
inline std::vector<double> translation_errors(const fusion::FusionRun& run, const Trajectory& truth) {
  std::vector<double> e;
  for (size_t i = 0; i < run.estimates.size(); ++i) {
    if (run.estimates[i].valid) e.push_back(pose_error(truth[i].pose, run.estimates[i].T_W_C).translation_m);
  }
  return e;
}

inline double mean_of(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / v.size();
}

}  // namespace camstick::testing
