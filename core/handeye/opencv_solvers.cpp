#include "core/handeye/opencv_solvers.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>

#include "core/geometry/se3.h"

namespace camstick::handeye {
namespace {

cv::HandEyeCalibrationMethod to_cv(OpenCvMethod method) {
  switch (method) {
    case OpenCvMethod::kTsai: return cv::CALIB_HAND_EYE_TSAI;
    case OpenCvMethod::kPark: return cv::CALIB_HAND_EYE_PARK;
    case OpenCvMethod::kHoraud: return cv::CALIB_HAND_EYE_HORAUD;
    case OpenCvMethod::kAndreff: return cv::CALIB_HAND_EYE_ANDREFF;
    case OpenCvMethod::kDaniilidis: return cv::CALIB_HAND_EYE_DANIILIDIS;
  }
  return cv::CALIB_HAND_EYE_TSAI;
}

void split(const std::vector<Pose>& poses, std::vector<cv::Mat>& R, std::vector<cv::Mat>& t) {
  R.reserve(poses.size());
  t.reserve(poses.size());
  for (const Pose& T : poses) {
    cv::Mat R_cv, t_cv;
    const Eigen::Matrix3d rotation = T.linear();
    const Eigen::Vector3d translation = T.translation();
    cv::eigen2cv(rotation, R_cv);
    cv::eigen2cv(translation, t_cv);
    R.push_back(R_cv);
    t.push_back(t_cv);
  }
}

}  // namespace

Pose solve_opencv(const std::vector<Pose>& T_W_H, const std::vector<Pose>& T_C_B, OpenCvMethod method) {
  std::vector<cv::Mat> R_gripper2base, t_gripper2base, R_target2cam, t_target2cam;
  split(T_W_H, R_gripper2base, t_gripper2base);
  split(T_C_B, R_target2cam, t_target2cam);
  cv::Mat R_cam2gripper, t_cam2gripper;
  cv::calibrateHandEye(R_gripper2base, t_gripper2base, R_target2cam, t_target2cam, R_cam2gripper, t_cam2gripper,
                       to_cv(method));
  Eigen::Matrix3d R;
  Eigen::Vector3d t;
  cv::cv2eigen(R_cam2gripper, R);
  cv::cv2eigen(t_cam2gripper, t);
  return se3::from_rt(R, t);
}

}  // namespace camstick::handeye
