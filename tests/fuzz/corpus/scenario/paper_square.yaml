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
  water: {preset: dyed_scattering}
  sun: {irradiance: [4.0, 4.0, 4.0]}
  seabed: {feature_size_m: 0.04, seed: 7}
fusion:
  controller_noise: {translation_sigma_m: 0.001, rotation_sigma_deg: 0.1}
  initial_sigma: {velocity_m_s: 0.5, angular_velocity_deg_s: 30.0, acceleration_m_s2: 1.0}
  timeout_s: 0.1
  reinitialize_after_s: 0.25
  average_max_skew_s: 0.002
  paper_ukf:
    alpha: 0.001
    beta: 2.0
    kappa: 0.0
    process_noise_per_s: [0.05, 0.05, 0.06, 0.0075, 0.0075, 0.015, 0.025, 0.025, 0.04,
                          0.01, 0.01, 0.02, 0.01, 0.01, 0.015]
  eskf:
    jerk_psd_m2_s5: 3.0e-5
    angular_acceleration_psd_rad2_s3: 1.0e-5
    gate_probability: 0.9999
