# Hand-eye calibration: is the paper's 20 sets x 50 images a good choice, and how many
# images does a calibration need for 0.3 mm?
#
# Axes: the number of sets N and the set size M of the combination (core/handeye), the
# amplitude of the calibration motion (azimuth, elevation and roll swing together) and the
# noise level (tracker and marker-pose noise scaled together from the paper's 1 mm, 0.1 deg
# per axis). Each run simulates one 140 s recording (1077 images at 7.7 Hz, enough for
# 20 x 50); the joint refinement always uses every usable sample of the recording, so its
# error answers "how good can this recording get", the combination's "how good are N x M".
# Run: camstick sweep scenarios/sweeps/handeye.yaml --out results/sweeps/handeye
name: handeye
question: Is the paper's 20 x 50 a good choice, and how many images does a calibration need for 0.3 mm?
scenario: ../paper_handeye.yaml
set: {datasets.count: 1}
seed: 9
seeds: 3
pipeline: {vision: oracle, calibrate: true}
axes:
  - {key: calibration.set_count, values: [5, 10, 20]}
  - {key: calibration.set_size, values: [10, 25, 50]}
  - {name: motion_amplitude_deg, keys: [motion.azimuth_amplitude_deg, motion.elevation_amplitude_deg,
                                        motion.roll_amplitude_deg], values: [10, 20]}
  - {name: noise_scale, scale: [tracker_noise.translation_sigma_m, tracker_noise.rotation_sigma_deg,
                                vision.translation_sigma_m, vision.rotation_sigma_deg,
                                calibration.joint_refinement.tracker_translation_sigma_m,
                                calibration.joint_refinement.tracker_rotation_sigma_deg,
                                calibration.joint_refinement.vision_translation_sigma_m,
                                calibration.joint_refinement.vision_rotation_sigma_deg], values: [1, 2]}
metrics: [handeye_combined_mm, handeye_combined_deg, handeye_joint_mm, handeye_joint_deg, handeye_images]
findings:
  - {kind: reference, metric: handeye_combined_mm, at: {calibration.set_count: 20, calibration.set_size: 50},
     where: {motion_amplitude_deg: 20, noise_scale: 1}}
  - {kind: threshold, metric: handeye_combined_mm, below: 0.3, cost: [calibration.set_count, calibration.set_size],
     where: {motion_amplitude_deg: 20, noise_scale: 1}}
  - {kind: threshold, metric: handeye_combined_mm, below: 0.3, cost: [calibration.set_count, calibration.set_size],
     where: {motion_amplitude_deg: 20, noise_scale: 2}}
  - {kind: best, metric: handeye_joint_mm, where: {calibration.set_count: 20, calibration.set_size: 50}}
  - {kind: reference, metric: handeye_joint_mm, at: {motion_amplitude_deg: 10, noise_scale: 1}}
