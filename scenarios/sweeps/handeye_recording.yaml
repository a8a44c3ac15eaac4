# Hand-eye calibration: how many images does the joint refinement need for 0.3 mm?
# The joint refinement (X_1, X_2 and T_W_B over every usable sample) on recordings of
# 13 to 140 s (100 to 1077 images at 7.7 Hz), at the paper's noise and twice it; the
# combination of N x M shrinks to the samples there are (handeye_images says how many).
# Run: camstick sweep scenarios/sweeps/handeye_recording.yaml --out results/sweeps/handeye_recording
name: handeye_recording
question: How many images does the joint refinement need for 0.3 mm?
scenario: ../paper_handeye.yaml
set: {datasets.count: 1}
seed: 11
seeds: 3
pipeline: {vision: oracle, calibrate: true}
axes:
  - {key: datasets.durations_s.0, values: [13, 26, 52, 91, 140]}
  - {name: noise_scale, scale: [tracker_noise.translation_sigma_m, tracker_noise.rotation_sigma_deg,
                                vision.translation_sigma_m, vision.rotation_sigma_deg,
                                calibration.joint_refinement.tracker_translation_sigma_m,
                                calibration.joint_refinement.tracker_rotation_sigma_deg,
                                calibration.joint_refinement.vision_translation_sigma_m,
                                calibration.joint_refinement.vision_rotation_sigma_deg], values: [1, 2]}
metrics: [handeye_samples, handeye_joint_mm, handeye_joint_deg, joint_sigma1_mm, handeye_combined_mm]
findings:
  - {kind: threshold, metric: handeye_joint_mm, below: 0.3, cost: [datasets.durations_s.0], where: {noise_scale: 1}}
  - {kind: threshold, metric: handeye_joint_mm, below: 0.3, cost: [datasets.durations_s.0], where: {noise_scale: 2}}
