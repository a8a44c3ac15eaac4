# The paper's simulated hand-eye calibration (paper_handeye.yaml) with T_C_B from
# rendered and detected images instead of oracle noise: the vision profile `rendered`
# leaves vision/target_in_camera.tum empty; `camstick render` draws the images and
# `camstick detect` measures T_C_B in them (experiment E2R runs both in memory).
# Everything else is paper_handeye.yaml's; see there for the choices.
name: paper_handeye_rendered
description: Paper's simulated hand-eye calibration, tracker noise 1 mm, 0.1 deg per axis, T_C_B from rendered images.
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
  profile: rendered
T_W_B: {t: [-1.1, -0.5, 0.0], rpy_deg: [0.0, 0.0, 0.0]}
camera:
  width_px: 1600
  height_px: 1200
  fx_px: 655.6
  fy_px: 655.6
  cx_px: 799.5
  cy_px: 599.5
  distortion: [0.0, 0.0, 0.0, 0.0]
  max_incidence_deg: 90.0
# Three 10 cm DICT_4X4_50 markers, one centred on each 15 cm face plate (a choice; the
# paper gives no sizes).
target:
  dictionary: DICT_4X4_50
  marker_size_m: 0.10
  plate_size_m: 0.15
  markers:
    - {id: 0, face: xy, center_m: [0.075, 0.075]}
    - {id: 1, face: yz, center_m: [0.075, 0.075]}
    - {id: 2, face: zx, center_m: [0.075, 0.075]}
# In air under room light, as the paper calibrates (the camera centred in its dome);
# linear 8-bit pixels like the paper's RAW images, with a little sensor noise.
render:
  supersampling: 3
  water: {preset: air}
  sun: {irradiance: [3.0, 3.0, 3.0]}
  sensor: {exposure: 1.0, noise_sigma: 0.004, encoding: linear}
# The calibration procedure of paper_handeye.yaml (see there), except the joint
# refinement's weight of T_C_B: the detected pose is far more precise than the oracle's
# 1 mm and 0.1 deg per axis (E2R's detection table and V1 measure by how much); the
# weight takes 0.1 mm and 0.02 deg per axis (a choice, with a margin for the
# view-dependent part of the error).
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
    vision_translation_sigma_m: 0.0001
    vision_rotation_sigma_deg: 0.02
