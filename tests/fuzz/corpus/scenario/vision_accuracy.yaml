name: vision_accuracy
description: Vision pipeline error over distance and viewing angle, clear water, sun light.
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
target:
  dictionary: DICT_4X4_50
  marker_size_m: 0.10
  plate_size_m: 0.15
  markers:
    - {id: 0, face: xy, center_m: [0.075, 0.075]}
    - {id: 1, face: yz, center_m: [0.075, 0.075]}
    - {id: 2, face: zx, center_m: [0.075, 0.075]}
render:
  supersampling: 3
  water: {preset: clear}
  sun: {irradiance: [3.5, 3.5, 3.5]}
  seabed: {feature_size_m: 0.04, seed: 7}
  sensor: {exposure: 1.0, noise_sigma: 0.004, encoding: linear}
