# Experiment E10 (camstick refine): the paper's square with the `vive-real` tracker of
# vive_real_square.yaml (the same motion, datasets, seed, rates, IMUs and fusion options),
# recorded so that the camera sees the target for part of the run, as the paper's real
# datasets behind its Table 5 did (they compare the tracked camera with the camera pose the
# markers give). Changes against vive_real_square.yaml, each a choice:
# - The stick turned by 180 deg about the vertical (attitude yaw 180 deg): the camera looks
#   along -x, at the wall where the target sits in its floor corner; the oracle sees the
#   target whenever the camera is inside the corner's open octant, 0.2 to 2 m away, with the
#   corner and its edges in the image (sim/simulator.cpp): about four images in five; on the
#   square's edge at y = -0.5 m the camera passes the target's face edge-on and loses it.
# - Oracle T_C_B with the paper's vision noise, 1 mm and 0.1 deg per axis (Sec. 4.2), as
#   paper_handeye.yaml has it.
# - A camera time offset of 10 % of a frame interval (13 ms at 7.7 Hz: the "large
#   synchronization error" the paper's Sec. 4.3 considers): images are stamped 13 ms after
#   their exposure, which refine must find.
# E10 also runs this scenario with the rotations of the calibration motion (+-20 deg about
# three axes, paper_handeye.yaml's choice) instead of the square's +-5/5/10 deg, set by
# --set-style overrides in experiments/refine_experiment.cpp: what X's part that the target
# views alone determine needs.
name: vive_real_refine
description: The vive-real square with the target in view part of the time and a 13 ms camera time offset (E10).
seed: 20230101
datasets:
  count: 5
  durations_s: [112, 124, 131, 138, 119]
rates:
  tracking_hz: 250
  camera_hz: 7.7
  camera_time_offset_s: 0.013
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
  attitude_deg: [0.0, 0.0, 180.0]
  rotation_amplitude_deg: [5.0, 5.0, 10.0]
  rotation_period_s: [23.0, 29.0, 37.0]
tracker_noise:
  profile: vive-real
  # E9's fitted values, to three significant digits.
  translation_sigma_m: 0.00079
  tilt_sigma_deg: 0.172
  yaw_sigma_deg: 0.0842
  correlation_time_s: 0.954
# A consumer MEMS IMU on each controller (sim/imu defaults, 1000 Hz), as in
# paper_square.yaml: for imu-eskf in E9's fusion table.
imu:
  devices: [1, 2]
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
# Rendered images: the paper's dyed and scattering tank under its diffuse "sun" lamps,
# with a textured seabed (render/render_options.h).
render:
  supersampling: 3
  water: {preset: dyed_scattering}
  sun: {irradiance: [4.0, 4.0, 4.0]}
  seabed: {feature_size_m: 0.04, seed: 7}
# Fusion (core/fusion; read strictly by core/fusion/fusion_yaml.h). The paper states no
# filter parameters: these are our choices, each with its reason.
fusion:
  # Noise assumed for a controller sample: the tracker model above, its translation sigma
  # and its larger (tilt) rotation sigma per axis, propagated to the camera through the
  # lever arm. The filters take it as white, but for eskf-gm and imu-eskf-gm, which model
  # it as the Gauss-Markov error it is, with the fitted correlation time (E9 shows the
  # difference).
  controller_noise: {translation_sigma_m: 0.00079, rotation_sigma_deg: 0.172, correlation_time_s: 0.954}
  # The motion at the first sample is unknown: 0.5 m/s, 30 deg/s and 1 m/s^2 are far above
  # what the hand-held stick does, so the first second is not overconfident.
  initial_sigma: {velocity_m_s: 0.5, angular_velocity_deg_s: 30.0, acceleration_m_s2: 1.0}
  # No accepted sample for 0.1 s (25 tracking intervals): the output is flagged invalid.
  timeout_s: 0.1
  # Every sample gated for 0.25 s: the state, not the data, is wrong; restart from the data.
  reinitialize_after_s: 0.25
  # Both controllers share the tracking stamps; half a 250 Hz interval of tolerance.
  average_max_skew_s: 0.002
  paper_ukf:
    # Wan and van der Merwe's values for Gaussian priors (robot_localization's defaults too).
    alpha: 0.001
    beta: 2.0
    kappa: 0.0
    # Q = diag(...) * dt, state order [p, q_xyz, v, angular velocity, a]: the template of
    # ROS robot_localization's UKF (the common ROS UKF, whose 15-D state the paper's
    # matches): x y z 0.05 0.05 0.06 m^2/s; roll pitch yaw 0.03 0.03 0.06 rad^2/s divided
    # by 4, as the quaternion's vector part is half the angle; v 0.025 0.025 0.04; angular
    # velocity 0.01 0.01 0.02; acceleration 0.01 0.01 0.015.
    process_noise_per_s: [0.05, 0.05, 0.06, 0.0075, 0.0075, 0.015, 0.025, 0.025, 0.04,
                          0.01, 0.01, 0.02, 0.01, 0.01, 0.015]
  eskf:
    # White jerk and white angular acceleration stand for the motion the model leaves out:
    # the square's corners and its slow rotations change the acceleration within a fraction
    # of a second. These values are the ones E4's process-noise sweep on dataset 1 shows
    # consistent (E4 reports the NEES and the error at ten times less and more noise).
    jerk_psd_m2_s5: 3.0e-5
    angular_acceleration_psd_rad2_s3: 1.0e-5
    # Keep 99.99 % of chi-square(6) (threshold 27.9): about one good sample in 10^4 is
    # refused (3 a minute at 2 x 250 Hz), while a controller jump of 2 cm or 1 deg
    # (squared Mahalanobis distance above 100) is always refused.
    gate_probability: 0.9999
# camstick refine (core/handeye/refine_options.h). The tracker's error model is the fusion's
# controller_noise above (its translation and tilt sigmas, the fitted correlation time), the
# gyroscopes' noise the fusion's IMU defaults, which are the simulated IMUs' (sim/imu); a
# target observation without a covariance of its own has the oracle's noise.
calibration:
  refine:
    vision_translation_sigma_m: 0.001
    vision_rotation_sigma_deg: 0.1
