input: tf
world_frame: world
controller_frames: [LHR-5A1B0001, LHR-5A1B0002]
controller_topics: [controller_1/pose, controller_2/pose]
imu_topics: [/controller_1/imu, /controller_2/imu]
camera_topic: /camera/camera_info
camera_type: camera_info
calibration: /work/wt-ros2node/results/.ros2_live.tmp.15735/handeye.yaml
filter: imu-eskf
fusion:
  controller_noise:
    translation_sigma_m: 0.001
    rotation_sigma_deg: 0.10000000000000001
    sample_covariance_scale: 1
    correlation_time_s: 0
    white_fraction: 0
  initial_sigma:
    velocity_m_s: 0.5
    angular_velocity_deg_s: 29.999999999999996
    acceleration_m_s2: 1
  timeout_s: 0.10000000000000001
  reinitialize_after_s: 0.25
  average_max_skew_s: 0.002
  history_size: 4500
  max_position_sigma_m: 0.01
  max_rotation_sigma_deg: 1
  agreement_window_s: 0.0050000000000000001
  max_speed_m_s: 1.5
  max_angular_speed_deg_s: 360
  paper_ukf:
    alpha: 0.001
    beta: 2
    kappa: 0
    process_noise_per_s: [0.050000000000000003, 0.050000000000000003, 0.059999999999999998, 0.0074999999999999997, 0.0074999999999999997, 0.014999999999999999, 0.025000000000000001, 0.025000000000000001, 0.040000000000000001, 0.01, 0.01, 0.02, 0.01, 0.01, 0.014999999999999999]
  eskf:
    jerk_psd_m2_s5: 3.0000000000000001e-05
    angular_acceleration_psd_rad2_s3: 1.0000000000000001e-05
    gate_probability: 0.99990000000000001
  imu:
    gyro_noise_density_deg_s_sqrt_hz: 0.013999999999999999
    gyro_bias_walk_deg_s2_sqrt_hz: 0.0057295779513082323
    gyro_initial_bias_deg_s: 0.20000000000000001
    accel_noise_density_m_s2_sqrt_hz: 0.0015
    accel_bias_walk_m_s3_sqrt_hz: 0.00020000000000000001
    accel_initial_bias_m_s2: 0.02
    initial_velocity_m_s: 0.10000000000000001
time_offset_s: 0
time_origin_s: first
camera_frame: camera
output_topic: /camstick/camera_pose
publish_tf: true
diagnostics_topic: /diagnostics
diagnostics_period_s: 1
out_dir: /work/wt-ros2node/results/.ros2_live.tmp.15735/node
write_period_s: 5
input_wait_s: 3
merge_max_wait_s: 0.20000000000000001
queue_size: 2000
