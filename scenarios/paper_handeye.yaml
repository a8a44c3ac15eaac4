# The paper's simulated hand-eye calibration (Winkel et al. 2023, Sec. 4.2): the camera
# keeps the three-marker target in view while the stick rotates about three axes;
# controller and marker-pose noise both 1 mm and 0.1 deg per axis; 20 sets of 50 samples.
#
# Choices where the paper is silent (stated here and in the report):
# - The calibration motion: the camera at 0.4-0.8 m from the target's corner, viewing
#   direction swinging +-20 deg in azimuth and elevation about the corner's diagonal and
#   rolling +-20 deg about the optical axis (so three rotation axes), periods 19-31 s.
# - Rates, stick geometry and camera as in paper_square.yaml (see there).
# - Five datasets of 140 s: 1077 images at 7.7 Hz, enough for 20 x 50 samples.
name: paper_handeye
description: Paper's simulated hand-eye calibration, tracker and vision noise 1 mm, 0.1 deg per axis.
seed: 20230202
datasets:
  count: 5
  durations_s: [140]
rates:
  tracking_hz: 250
  camera_hz: 7.7
stick:
  T_S_H1: {t: [0.0, 0.263, 0.0], rpy_deg: [0.0, 0.0, 89.75]}
  T_S_H2: {t: [0.0, -0.263, 0.0], rpy_deg: [0.0, 0.0, -89.75]}
  T_S_C: {t: [0.0, 0.0, -0.9], rpy_deg: [-90.0, 0.0, -90.0]}
motion:
  type: handeye
  look_at_B: [0.06, 0.06, 0.06]
  view_direction_B: [1.0, 1.0, 0.8]
  distance_range_m: [0.4, 0.8]
  azimuth_amplitude_deg: 20.0
  elevation_amplitude_deg: 20.0
  roll_amplitude_deg: 20.0
  periods_s: [19.0, 23.0, 29.0, 31.0]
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
# The calibration target (the paper does not give its dictionary or sizes; a choice):
# three 10 cm DICT_4X4_50 markers (ids 0, 1, 2), one centred on each 15 cm face plate of
# the 3D corner, B's origin at the vertex (see core/vision/target_yaml.h).
target:
  dictionary: DICT_4X4_50
  marker_size_m: 0.10
  plate_size_m: 0.15
  markers:
    - {id: 0, face: xy, center_m: [0.075, 0.075]}
    - {id: 1, face: yz, center_m: [0.075, 0.075]}
    - {id: 2, face: zx, center_m: [0.075, 0.075]}
# Rendered images (vision profile `rendered`, see paper_handeye_rendered.yaml): the paper
# calibrates in air with the camera centred in its dome, in the empty tank under room
# light (render/render_options.h).
render:
  supersampling: 3
  water: {preset: air}
  sun: {irradiance: [3.0, 3.0, 3.0]}
# The calibration procedure (core/handeye, read by `camstick calibrate` and E2/E3/E5).
# The paper's: 20 sets of 50 samples, one calibration per set, an equal-weight Ceres
# combination. Choices where the paper is silent (stated here and in the report): the
# solver, Park-Martin: the paper cites Tsai-Lenz, but Tsai-Lenz parametrises the rotation
# of X by tan(theta/2) and X_1 = T_H1_C of this stick rotates by almost 180 deg, where
# that is singular (E2's solver table shows what it costs); sets drawn interleaved over the
# whole recording (disjoint, each seeing the whole motion); and the joint refinement of
# X_1, X_2, T_W_B over all samples weighted with the scenario's own noise.
calibration:
  solver: park
  set_count: 20
  set_size: 50
  set_selection: interleaved
  min_pair_rotation_deg: 1.0
  joint_refinement:
    enabled: true
    robust_loss: huber
    robust_scale: 5.12
    tracker_translation_sigma_m: 0.001
    tracker_rotation_sigma_deg: 0.1
    vision_translation_sigma_m: 0.001
    vision_rotation_sigma_deg: 0.1
