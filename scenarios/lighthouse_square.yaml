# The paper's square (paper_square.yaml) tracked by the physical tracker model of issue 10:
# the `lighthouse` profile (sim/lighthouse): first-generation sweeps of two base stations
# through a Bullet scene (sim/world), the open pose solver, and each controller's IMU
# fused in the tracker, so errors and dropouts come from geometry and occlusion.
#
# Choices where the paper is silent (stated here and in the reports):
# - Base stations: the paper's 2.3 m above the floor and about 4.2 m apart, on the far
#   long side of the tank (y = -1.6 m) at x = -2.1 and +2.1 m, looking at the tank's
#   centre 1 m above the floor; the operator walks on the near side (y = +1.05 m), so
#   they do not stand between the stations and the controllers (the paper's rule), and
#   their torso (0.17 m radius) stays clear of controller 1, whose head reaches
#   y = 0.5 + 0.263 + 0.05 m at the square's near edge.
#   150 x 110 deg field of view (the paper's).
# - Sweeps: generation 1.0 (60 Hz rotors, one sweep per 1/120 s slot, horizontal and
#   vertical alternating, the two stations taking turns: 30 Hz per station and axis).
#   Timing jitter 250 ns (0.094 mrad of rotor angle): a choice that puts one diode's
#   angle error at 0.2-0.3 mm at the tank's 2-3 m range.
# - Constellation: 24 diodes on a 0.1 m ring (sim/lighthouse/constellation.h), a choice.
# - IMU: a consumer MEMS part (BMI055-class data sheet values) at 1000 Hz on each
#   controller; the same samples are the dataset's IMU stream.
# - The tracker flags its pose invalid 0.5 s after the last optical fix (IMU only until then).
name: lighthouse_square
description: Paper's square with the physical lighthouse tracker (Bullet scene, sweeps, pose solver, IMU).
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
  profile: lighthouse
  generation: 1
  rotor_hz: 60.0
  timing_jitter_s: 2.5e-7
  max_incidence_deg: 80.0
  lost_after_s: 0.5
  constellation: {preset: vive_controller}
imu:
  devices: [1, 2]
  rate_hz: 1000.0
  gyro_noise_density_deg_s_sqrt_hz: 0.014
  gyro_bias_walk_deg_s2_sqrt_hz: 0.0057
  gyro_initial_bias_deg_s: 0.2
  accel_noise_density_m_s2_sqrt_hz: 0.0015
  accel_bias_walk_m_s3_sqrt_hz: 0.0002
  accel_initial_bias_m_s2: 0.02
world:
  tank: {size_m: [2.2, 1.0, 0.8], center_W: [0.0, 0.0], wall_thickness_m: 0.02, rim_width_m: 0.05, rim_height_m: 0.03}
  stick: {pole_radius_m: 0.015, crossbar_radius_m: 0.012, controller_radius_m: 0.05, controller_length_m: 0.10,
          housing_radius_m: 0.08, housing_length_m: 0.25}
  target: {plate_size_m: 0.15, plate_thickness_m: 0.005}
  operator: {walk_line_y_m: 1.05, facing: -y, hip_height_m: 0.95, shoulder_height_m: 1.45, shoulder_width_m: 0.40,
             torso_radius_m: 0.17, head_radius_m: 0.11, arm_radius_m: 0.05,
             grips_S: [[0.0, 0.0, -0.15], [0.0, 0.0, -0.35]]}
  base_stations:
    - {name: lighthouse_1, position_W: [-2.1, -1.6, 2.3], look_at_W: [0.0, 0.0, 1.0], fov_deg: [150.0, 110.0]}
    - {name: lighthouse_2, position_W: [2.1, -1.6, 2.3], look_at_W: [0.0, 0.0, 1.0], fov_deg: [150.0, 110.0]}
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
  controller_noise:
    # Noise assumed for a controller sample without its own covariance (1 mm, 0.1 deg per
    # axis, propagated to the camera through the lever arm); the lighthouse tracker's
    # samples carry their own.
    translation_sigma_m: 0.001
    rotation_sigma_deg: 0.1
    # The tracker's 250 Hz poses come from its IMU filter between optical fixes 33 ms
    # apart, so consecutive errors are correlated and a filter that takes each sample as
    # independent is overconfident. Their covariance is scaled by this factor: a fusion
    # tuning choice, the value for which the fused NEES is within its bounds (asserted by
    # LighthouseTracker.FusionThroughATwoSecondOcclusionOfOneControllerStaysValidAndHonest).
    # It lies between 1 and the statistical inefficiency of the tracker's error (samples
    # per independent one, LighthouseTracker.ErrorsAreCorrelatedAtLeastAsTheScaleAssumes):
    # the fusion forgets faster than the tracker's errors decorrelate.
    sample_covariance_scale: 20.0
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
    # the values of paper_square.yaml (the same motion).
    jerk_psd_m2_s5: 3.0e-5
    angular_acceleration_psd_rad2_s3: 1.0e-5
    # Keep 99.99 % of chi-square(6) (threshold 27.9): about one good sample in 10^4 is
    # refused (3 a minute at 2 x 250 Hz), while a controller jump of 2 cm or 1 deg
    # (squared Mahalanobis distance above 100) is always refused.
    gate_probability: 0.9999
