# The paper's underwater datasets (Sec. 6.1, Fig. 10): a lawn-mower pattern over the
# tank's scene, about 2000 images at 7.7 Hz (260 s).
# Choices where the paper is silent: five lanes over x in [-0.8, 0.8] m, y in
# [-0.3, 0.3] m, the camera looking straight down (nadir) 0.35 m above the tank floor,
# the mean speed of the paper's experiment (56.8 mm/s), small roll/pitch wobble of a
# hand-held stick. Rates, controllers and camera as in paper_square.yaml.
name: underwater_lawnmower
description: Lawn-mower survey of the tank floor with a nadir camera, paper tracker noise.
seed: 20230303
datasets:
  count: 1
  durations_s: [260]
rates:
  tracking_hz: 250
  camera_hz: 7.7
stick:
  T_S_H1: {t: [0.0, 0.263, 0.0], rpy_deg: [0.0, 0.0, 89.75]}
  T_S_H2: {t: [0.0, -0.263, 0.0], rpy_deg: [0.0, 0.0, -89.75]}
  T_S_C: {t: [0.0, 0.0, -0.9], rpy_deg: [180.0, 0.0, -90.0]}
motion:
  type: lawnmower
  x_range_m: [-0.8, 0.8]
  y_range_m: [-0.3, 0.3]
  height_m: 1.25
  lanes: 5
  speed_m_s: 0.0568
  corner_radius_m: 0.05
  attitude_deg: [0.0, 0.0, 0.0]
  rotation_amplitude_deg: [2.0, 2.0, 0.0]
  rotation_period_s: [17.0, 19.0, 23.0]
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
