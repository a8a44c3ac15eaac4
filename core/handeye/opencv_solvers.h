#pragma once
/// OpenCV's cv::calibrateHandEye (OpenCV 4.6) behind camstick's solver interface, for
/// comparison. OpenCV forms every pair i < j itself, so camstick's small-rotation
/// filter does not apply to these methods. OpenCV 4.6 predates upstream fixes (the
/// quaternion sign in HORAUD and DANIILIDIS, near-zero rotation pairs in TSAI): camstick
/// tests against TSAI and PARK only and reports the others as they behave.
#include <string>
#include <vector>

#include "core/geometry/types.h"

namespace camstick::handeye {

enum class OpenCvMethod { kTsai, kPark, kHoraud, kAndreff, kDaniilidis };

/// X = T_H_C (m) from the controller poses T_W_H ("gripper2base") and the target poses
/// T_C_B ("target2cam"), by OpenCV's method `method`.
Pose solve_opencv(const std::vector<Pose>& T_W_H, const std::vector<Pose>& T_C_B, OpenCvMethod method);

}  // namespace camstick::handeye
