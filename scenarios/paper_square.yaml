# The paper's evaluation scenario (Winkel et al. 2023, Sec. 4): the stick moved along the
# edges of a square of about 1 m with rotations about all three axes, at the 56.8 mm/s of
# the paper's experiment; five datasets of 110-140 s (the paper's tracking table).
#
# Choices where the paper is silent (stated here and in the report):
# - Rates: the paper does not state its simulation rate. Tracking at 250 Hz (the Vive's
#   pose rate through OpenVR is of that order) and images at 7.7 Hz, the paper's mean
#   frame rate.
# - Geometry: "two controllers rotated 180 deg to each other, upright, about 0.52 m
#   between their origins" and the camera "about 0.9 m below the controllers". We read
#   that as: both controllers on a horizontal cross-bar, 0.526 m apart (the paper's
#   measured mean, 526 mm), turned 179.5 deg to each other about the vertical stick
#   axis (the paper's measured 179.47-179.50 deg), and the camera 0.9 m below their
#   midpoint, looking horizontally. This reading is a choice.
# - The square's rotation profile: sinusoids of 5, 5 and 10 deg amplitude about the
#   stick's x, y and z axes with incommensurate periods; corners rounded with 0.1 m
#   control spacing of a C2 cubic B-spline.
name: paper_square
description: Paper's simulated square trajectory, paper tracker noise (1 mm, 0.1 deg per axis).
seed: 20230101
datasets:
  count: 5
  durations_s: [112, 124, 131, 138, 119]
rates:
  tracking_hz: 250
  camera_hz: 7.7
stick:
  T_S_H1: {t: [0.0, 0.263, 0.0], rpy_deg: [0.0, 0.0, 89.75]}
  T_S_H2: {t: [0.0, -0.263, 0.0], rpy_deg: [0.0, 0.0, -89.75]}
  T_S_C: {t: [0.0, 0.0, -0.9], rpy_deg: [-90.0, 0.0, -90.0]}
motion:
  type: square
  center_W: [0.0, 0.0, 1.35]
  edge_m: 1.0
  speed_m_s: 0.0568
  corner_radius_m: 0.1
  attitude_deg: [0.0, 0.0, 0.0]
  rotation_amplitude_deg: [5.0, 5.0, 10.0]
  rotation_period_s: [23.0, 29.0, 37.0]
tracker_noise:
  profile: paper
  translation_sigma_m: 0.001
  rotation_sigma_deg: 0.1
vision:
  profile: oracle
  translation_sigma_m: 0.001
  rotation_sigma_deg: 0.1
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
