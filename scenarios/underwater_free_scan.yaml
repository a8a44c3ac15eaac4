# The paper's underwater datasets (Sec. 6.1): "a free 3D scanning scheme to capture the
# impact of depth variations", about 2000 images at 7.7 Hz (260 s).
# Choices where the paper is silent: a smooth random scan (three seeded sinusoids per
# axis) within +-0.6 m, +-0.25 m, +-0.12 m of the tank centre at stick height 1.3 m,
# yaw within +-30 deg and tilts within +-8 deg; the camera looks horizontally as in
# paper_square.yaml (same controllers and rates).
name: underwater_free_scan
description: Free 3D scan of the tank volume, paper tracker noise.
seed: 20230404
datasets:
  count: 1
  durations_s: [260]
rates:
  tracking_hz: 250
  camera_hz: 7.7
stick:
  T_S_H1: {t: [0.0, 0.263, 0.0], rpy_deg: [0.0, 0.0, 89.75]}
  T_S_H2: {t: [0.0, -0.263, 0.0], rpy_deg: [0.0, 0.0, -89.75]}
  T_S_C: {t: [0.0, 0.0, -0.9], rpy_deg: [-90.0, 0.0, -90.0]}
motion:
  type: free_scan
  center_W: [0.0, 0.0, 1.3]
  half_extent_m: [0.6, 0.25, 0.12]
  mean_period_s: 40.0
  yaw_amplitude_deg: 30.0
  tilt_amplitude_deg: 8.0
tracker_noise:
  profile: paper
  translation_sigma_m: 0.001
  rotation_sigma_deg: 0.1
vision:
  profile: none
# The target in a floor corner of the tank (2.2 m x 1 m, 0.8 m deep, floor at z = 0),
# its axes along the corner's three edges, pointing into the tank.
T_W_B: {t: [-1.1, -0.5, 0.0], rpy_deg: [0.0, 0.0, 0.0]}
# Basler 1600x1200, 4.5 um pixels, 2.95 mm fisheye: f = 2.95 mm / 4.5 um = 655.6 px,
# an equidistant model (OpenCV fisheye, distortion zero) giving about 143 deg / 106 deg
# horizontal / vertical field of view, as the lens' data sheet states.
camera:
  width_px: 1600
  height_px: 1200
  fx_px: 655.6
  fy_px: 655.6
  cx_px: 799.5
  cy_px: 599.5
  distortion: [0.0, 0.0, 0.0, 0.0]
  max_incidence_deg: 90.0
