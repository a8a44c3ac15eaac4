// E8 on short runs: the IMU-aided filter against the pose-only one on the paper's noise,
// and both through the occlusion of controller 1 by the physical tracker.
#include "experiments/imu_fusion_experiment.h"

#include <gtest/gtest.h>

#include <cmath>

namespace camstick::experiments {
namespace {

const ImuFusionRow& find(const ImuFusionResult& r, const std::string& key, const std::string& filter) {
  for (const ImuFusionRow& row : r.rows) {
    if (row.case_key == key && row.filter == filter) return row;
  }
  throw std::logic_error("no row " + key + " " + filter);
}

TEST(ImuFusionExperiment, TheImuHelpsOnThePapersNoiseAndTheOcclusionKeepsAValidPose) {
  ReproduceOptions options;
  options.scenario_dir = std::string(CAMSTICK_SOURCE_DIR) + "/scenarios";
  options.max_duration_s = 25.0;
  options.figures = false;
  options.progress = false;
  const ImuFusionResult r = run_imu_fusion(options);
  ASSERT_EQ(r.cases.size(), 4u);
  // 20 s after the burn-in at 250 Hz: the IMU's information about the motion between
  // samples lowers the error; a quieter IMU lowers it further.
  const ImuFusionRow& eskf = find(r, "consumer_imu", "eskf");
  const ImuFusionRow& imu = find(r, "consumer_imu", "imu-eskf");
  const ImuFusionRow& quiet = find(r, "low_noise_imu", "imu-eskf");
  EXPECT_LT(imu.translation_mean_mm, eskf.translation_mean_mm);
  EXPECT_LT(imu.rotation_mean_deg, eskf.rotation_mean_deg);
  EXPECT_LT(quiet.translation_mean_mm, imu.translation_mean_mm);
  // The covariance's own prediction of the mean error matches the error: over 20 s the
  // error's correlation time (about 0.2 s, the filter's constant) leaves ~100 independent
  // samples, so the measured mean |e| scatters by about 0.4 / sqrt(100) = 4 % (|e| of a
  // 3-D Gaussian has a relative std of 0.42); 15 % is more than 3 of those.
  const ImuFusionRow& three = find(r, "camera_imu", "imu-eskf");
  for (const ImuFusionRow* row : {&imu, &quiet, &three}) {
    EXPECT_NEAR(row->predicted_translation_mean_mm / row->translation_mean_mm, 1.0, 0.15) << row->case_key;
  }
  // A third IMU (beside the camera) on the same pose samples: more information, so the
  // covariance's prediction is lower, by the (3/2)^(1/8..1/4) of the accelerometer and
  // gyro terms (5-10 %), which is below the 15 % scatter of the measured means over 20 s.
  EXPECT_LT(three.predicted_translation_mean_mm, imu.predicted_translation_mean_mm);
  // imu-eskf uses every IMU sample (those before its first pose choose the IMUs it
  // combines); eskf and the smoother use none of them.
  EXPECT_EQ(three.imu_not_used, 0);
  EXPECT_EQ(imu.imu_not_used, 0);
  EXPECT_GT(eskf.imu_not_used, 25L * 2 * 900);  // two 1000 Hz IMUs over 25 s
  EXPECT_EQ(find(r, "consumer_imu", "rts-eskf").imu_not_used, eskf.imu_not_used);
  // The occlusion window lies inside the shortened run; controller 2 carries both
  // filters through it without an invalid stamp.
  const ImuFusionCase& occlusion = r.cases[3];
  ASSERT_EQ(occlusion.key, "lighthouse_occlusion");
  EXPECT_GT(occlusion.occlusion_from_s, r.burn_in_s);
  EXPECT_LT(occlusion.occlusion_to_s, occlusion.duration_s);
  for (const char* filter : {"eskf", "imu-eskf"}) {
    const ImuFusionRow& row = find(r, "lighthouse_occlusion", filter);
    EXPECT_EQ(row.invalid, 0) << filter;
    EXPECT_FALSE(std::isnan(row.occluded_translation_mean_mm)) << filter;
  }
  // On the lighthouse tracker the IMU-aided filter and its smoother fuse the optical
  // fixes, so the controllers' IMUs are counted once: their NEES (1 s apart after the
  // burn-in) within the bounds E8 computes, every IMU sample used.
  for (const char* filter : {"imu-eskf", "rts-imu-eskf"}) {
    const ImuFusionRow& row = find(r, "lighthouse_occlusion", filter);
    EXPECT_EQ(row.poses, "optical fixes") << filter;
    EXPECT_EQ(row.imu_not_used, 0) << filter;
    EXPECT_EQ(row.invalid, 0) << filter;
    EXPECT_GE(row.nees_mean, row.nees_lower) << filter;
    EXPECT_LE(row.nees_mean, row.nees_upper) << filter;
  }
  EXPECT_EQ(find(r, "lighthouse_occlusion", "eskf").poses, "controller poses");
  // The smoother over imu-eskf uses every IMU sample on the paper's noise too.
  EXPECT_EQ(find(r, "consumer_imu", "rts-imu-eskf").imu_not_used, 0);
  // The report states the table's numbers and passes the number check's input shape.
  const ExperimentResult report = report_imu_fusion(r);
  EXPECT_EQ(report.json["rows"].size(), r.rows.size());
  EXPECT_NE(report.markdown.find("Through an occlusion"), std::string::npos);
}

}  // namespace
}  // namespace camstick::experiments
