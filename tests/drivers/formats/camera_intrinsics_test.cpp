// Camera files shaped as the tools write them, recognised by their keys: OpenVINS'
// kalibr_imucam_chain.yaml (a "%YAML:1.0" line above a Kalibr camchain, T_imu_cam or
// T_cam_imu, two cameras), Kalibr's own camchain-imucam output, OpenCV's calibration
// sample output with fisheye_model 0 and 1, ROS's camera_calibration_parsers YAML; models
// camstick has not are refused by name.
#include "drivers/formats/camera_intrinsics.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/errors.h"

namespace camstick::drivers {
namespace {

using ::testing::HasSubstr;

std::string error_of(const std::string& text, const std::string& camera = "cam0") {
  try {
    parse_intrinsics(text, "camera.yaml", camera);
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted";
}

// The layout of OpenVINS' config/tum_vi/kalibr_imucam_chain.yaml (TUM-VI's equidistant
// fisheye calibration): "%YAML:1.0" with a comment, then Kalibr's keys per camera.
const char* const kOpenVinsTumVi = R"(%YAML:1.0 # a directive OpenVINS' loader wants

cam0:
  T_cam_imu:
    - [-0.9995250378696743, 0.029615343885863205, -0.008522328211654736, 0.04727988224914392]
    - [0.0075019185074052044, -0.03439736061393144, -0.9993800792498829, -0.047443232143367084]
    - [-0.02989013031643309, -0.998969345370175, 0.03415885127385616, -0.0681999605066297]
    - [0.0, 0.0, 0.0, 1.0]
  cam_overlaps: [1]
  camera_model: pinhole
  distortion_coeffs: [0.0034823894022493434, 0.0007150348452162257, -0.0020532361418706202, 0.00020293673591811182]
  distortion_model: equidistant
  intrinsics: [190.97847715128717, 190.9733070521226, 254.93170605935475, 256.8974428996504]
  resolution: [512, 512]
  rostopic: /cam0/image_raw


cam1:
  T_cam_imu:
    - [-0.9995110484978581, 0.030299116376600627, -0.0077218830287333565, -0.053697434688869734]
    - [0.008104079263822521, 0.012511643720192351, -0.9998888851620987, -0.046131737923635924]
    - [-0.030199136245891378, -0.9994625667418545, -0.012751072573940885, -0.07149261284195751]
    - [0.0, 0.0, 0.0, 1.0]
  cam_overlaps: [0]
  camera_model: pinhole
  distortion_coeffs: [0.0034003170790442797, 0.001766278153469831, -0.00266312569781606, 0.0003299517423931039]
  distortion_model: equidistant
  intrinsics: [190.44236969414825, 190.4344384721956, 252.59949716835982, 254.91723064636983]
  resolution: [512, 512]
  rostopic: /cam1/image_raw)";

TEST(CameraIntrinsics, AnOpenVinsCamchainWithItsYamlDirectiveIsKalibr) {
  const IntrinsicsRead cam0 = parse_intrinsics(kOpenVinsTumVi, "kalibr_imucam_chain.yaml");
  EXPECT_EQ(cam0.format, "kalibr camchain cam0");
  EXPECT_EQ(cam0.camera.width_px, 512);
  EXPECT_EQ(cam0.camera.fx_px, 190.97847715128717);
  EXPECT_EQ(cam0.camera.cy_px, 256.8974428996504);
  EXPECT_EQ(cam0.camera.distortion[3], 0.00020293673591811182);
  const IntrinsicsRead cam1 = parse_intrinsics(kOpenVinsTumVi, "kalibr_imucam_chain.yaml", "cam1");
  EXPECT_EQ(cam1.camera.fx_px, 190.44236969414825);
  EXPECT_THAT(error_of(kOpenVinsTumVi, "cam2"),
              HasSubstr("camera.yaml:1: no camera 'cam2' in the Kalibr camchain (it has cam0, cam1; expected "
                        "--camera-name to name one)"));
}

// OpenVINS' EuRoC camchain: radtan (and T_imu_cam, OpenVINS' own key), refused by name.
TEST(CameraIntrinsics, ARadtanCamchainIsRefusedByName) {
  const std::string euroc = "%YAML:1.0\n\ncam0:\n  T_imu_cam:\n    - [0.0148655429818, -0.999880929698, "
                            "0.00414029679422, -0.0216401454975]\n    - [0.999557249008, 0.0149672133247, "
                            "0.025715529948, -0.064676986768]\n    - [-0.0257744366974, 0.00375618835797, "
                            "0.999660727178, 0.00981073058949]\n    - [0.0, 0.0, 0.0, 1.0]\n  cam_overlaps: [1]\n"
                            "  camera_model: pinhole\n  distortion_coeffs: [-0.28340811, 0.07395907, 0.00019359, "
                            "1.76187114e-05]\n  distortion_model: radtan\n  intrinsics: [458.654, 457.296, 367.215, "
                            "248.375]\n  resolution: [752, 480]\n  rostopic: /cam0/image_raw\n";
  EXPECT_EQ(error_of(euroc), "camera.yaml:12: key 'cam0.distortion_model' is 'radtan' (expected one of: equidistant)");
  std::string omni = euroc;
  omni.replace(omni.find("camera_model: pinhole"), 21, "camera_model: omni");
  EXPECT_THAT(error_of(omni), HasSubstr("key 'cam0.camera_model' is 'omni' (expected one of: pinhole)"));
}

// Kalibr's own kalibr_calibrate_imu_camera output: no directive, T_cam_imu and the time shift.
TEST(CameraIntrinsics, KalibrsImuCameraOutputIsRead) {
  const std::string text = "cam0:\n  T_cam_imu:\n  - [1.0, 0.0, 0.0, 0.01]\n  - [0.0, 1.0, 0.0, 0.02]\n"
                           "  - [0.0, 0.0, 1.0, 0.03]\n  - [0.0, 0.0, 0.0, 1.0]\n  cam_overlaps: []\n"
                           "  camera_model: pinhole\n  distortion_coeffs: [-0.013, 0.021, -0.011, 0.002]\n"
                           "  distortion_model: equidistant\n  intrinsics: [655.5, 655.7, 799.1, 600.2]\n"
                           "  resolution: [1600, 1200]\n  rostopic: /camera/image_raw\n  timeshift_cam_imu: 0.0042\n";
  const IntrinsicsRead r = parse_intrinsics(text, "camchain-imucam.yaml");
  EXPECT_EQ(r.camera.fx_px, 655.5);
  EXPECT_EQ(r.camera.distortion[0], -0.013);
}

/// OpenCV's calibration sample output (saveCameraParams), with `fisheye_model` and the
/// coefficients given.
std::string opencv_sample(int fisheye_model, const std::string& coefficients, int count) {
  return "%YAML:1.0\n---\ncalibration_time: \"Tue 11 Jun 2024 10:00:00 CEST\"\nnr_of_frames: 25\n"
         "image_width: 1600\nimage_height: 1200\nboard_width: 9\nboard_height: 6\nsquare_size: 25.\n"
         "flags: 0\nfisheye_model: " + std::to_string(fisheye_model) + "\n"
         "camera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n"
         "   data: [ 655.5, 0., 799.1, 0., 655.7, 600.2, 0., 0., 1. ]\n"
         "distortion_coefficients: !!opencv-matrix\n   rows: " + std::to_string(count) + "\n   cols: 1\n   dt: d\n"
         "   data: [ " + coefficients + " ]\navg_reprojection_error: 0.31\n";
}

TEST(CameraIntrinsics, OpenCvsPinholeModelIsNotReadAsAFisheye) {
  // Four pinhole coefficients (k1 k2 p1 p2): the count fits the fisheye, the model does not.
  EXPECT_THAT(error_of(opencv_sample(0, "-0.28, 0.07, 0.0002, 0.00002", 4)),
              HasSubstr("camera.yaml:11: key 'fisheye_model' is 0: OpenCV's pinhole model (distortion k1 k2 p1 p2 "
                        "[k3 ...]) (expected fisheye_model: 1, OpenCV's fisheye model"));
  EXPECT_THAT(error_of(opencv_sample(0, "-0.28, 0.07, 0.0002, 0.00002, 0.01", 5)),
              HasSubstr("key 'fisheye_model' is 0: OpenCV's pinhole model"));
  const IntrinsicsRead fisheye = parse_intrinsics(opencv_sample(1, "-0.013, 0.021, -0.011, 0.002", 4), "fisheye.yml");
  EXPECT_EQ(fisheye.format, "opencv filestorage, fisheye_model: 1");
  EXPECT_EQ(fisheye.camera.fx_px, 655.5);
  EXPECT_EQ(fisheye.camera.distortion[2], -0.011);
  // Without either key: read as the fisheye, and said so.
  std::string bare = opencv_sample(1, "-0.013, 0.021, -0.011, 0.002", 4);
  bare.erase(bare.find("fisheye_model: 1\n"), 17);
  EXPECT_EQ(parse_intrinsics(bare, "bare.yml").format,
            "opencv filestorage, 4 coefficients and no fisheye_model key: read as OpenCV's fisheye model");
}

// ROS's camera_calibration_parsers YAML: OpenCV's key names without !!opencv-matrix and dt,
// the model in distortion_model.
TEST(CameraIntrinsics, RosCameraInfoYamlIsReadByItsDistortionModel) {
  const std::string ros = "image_width: 1600\nimage_height: 1200\ncamera_name: stick_camera\n"
                          "camera_matrix:\n  rows: 3\n  cols: 3\n  data: [655.5, 0, 799.1, 0, 655.7, 600.2, 0, 0, 1]\n"
                          "distortion_model: equidistant\ndistortion_coefficients:\n  rows: 1\n  cols: 4\n"
                          "  data: [-0.013, 0.021, -0.011, 0.002]\nrectification_matrix:\n  rows: 3\n  cols: 3\n"
                          "  data: [1, 0, 0, 0, 1, 0, 0, 0, 1]\nprojection_matrix:\n  rows: 3\n  cols: 4\n"
                          "  data: [655.5, 0, 799.1, 0, 0, 655.7, 600.2, 0, 0, 0, 1, 0]\n";
  EXPECT_EQ(parse_intrinsics(ros, "camera_info.yaml").camera.cx_px, 799.1);
  std::string plumb_bob = ros;
  plumb_bob.replace(plumb_bob.find("equidistant"), 11, "plumb_bob");
  EXPECT_THAT(error_of(plumb_bob), HasSubstr("camera.yaml:8: key 'distortion_model' is 'plumb_bob' (expected "
                                             "equidistant (OpenCV's fisheye model"));
}

TEST(CameraIntrinsics, KeysOfTwoFormatsAreAnError) {
  EXPECT_THAT(error_of(std::string(kOpenVinsTumVi) + "\ncamera_matrix: 1\n"),
              HasSubstr("camera.yaml:1: keys of more than one camera format"));
}

}  // namespace
}  // namespace camstick::drivers
