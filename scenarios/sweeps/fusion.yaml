# Fusion: which filter, how much process noise, and what do one controller instead of two
# and a longer lever arm (the camera further below the controllers) cost?
# Each run: 30 s of the paper's square (1.7 m of path), perfect hand-eye calibration,
# error of the fused camera pose against the truth at every tracking stamp.
# process_noise_scale multiplies both filters' process noise (the ESKF's jerk and angular
# acceleration densities, the paper UKF's 15 diagonal entries) of paper_square.yaml.
# Run: camstick sweep scenarios/sweeps/fusion.yaml --out results/sweeps/fusion
name: fusion
question: Which filter and process noise, and what do one controller and a longer lever arm cost?
scenario: ../paper_square.yaml
set: {datasets.count: 1, datasets.durations_s: [30]}
seed: 21
seeds: 2
pipeline: {vision: oracle, fuse: true, fuse_calibration: truth}
axes:
  - {key: pipeline.filter, values: [eskf, paper-ukf]}
  - {name: process_noise_scale, scale: [fusion.eskf.jerk_psd_m2_s5, fusion.eskf.angular_acceleration_psd_rad2_s3,
                                        fusion.paper_ukf.process_noise_per_s], values: [0.1, 1, 10]}
  - {key: pipeline.controllers, values: [1, 2]}
  - {name: lever_arm_m, keys: [stick.T_S_C.t.2], factors: [-1], values: [0.5, 0.9, 1.5]}
metrics: [fusion_mm, fusion_deg, fusion_nees]
findings:
  - {kind: best, metric: fusion_mm}
  - {kind: reference, metric: fusion_mm, at: {pipeline.filter: eskf, process_noise_scale: 1},
     where: {pipeline.controllers: 2, lever_arm_m: 0.9}}
  - {kind: reference, metric: fusion_mm, at: {pipeline.controllers: 1}, where: {pipeline.filter: eskf, process_noise_scale: 1}}
