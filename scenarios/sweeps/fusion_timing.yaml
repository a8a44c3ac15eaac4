# Fusion: tracking rate, controller separation and an unmodelled time offset between the
# images and the tracking, with the error-state filter of paper_square.yaml.
# Each run: 30 s of the paper's square, perfect hand-eye calibration; the error at the
# image stamps is against the camera at the true exposure times, so an offset shows as
# speed x offset (56.8 mm/s x 10 ms = 0.57 mm).
# Run: camstick sweep scenarios/sweeps/fusion_timing.yaml --out results/sweeps/fusion_timing
name: fusion_timing
question: How do tracking rate, controller separation and a time offset change the camera pose error?
scenario: ../paper_square.yaml
set: {datasets.count: 1, datasets.durations_s: [30]}
seed: 22
seeds: 2
pipeline: {vision: oracle, fuse: true, filter: eskf}
axes:
  - {key: rates.tracking_hz, values: [30, 90, 250]}
  - {name: separation_m, keys: [stick.T_S_H1.t.1, stick.T_S_H2.t.1], factors: [0.5, -0.5], values: [0.2, 0.526, 1.0]}
  - {key: rates.camera_time_offset_s, values: [0, 0.01, 0.05]}
metrics: [fusion_mm, fusion_deg, fusion_at_images_mm]
findings:
  - {kind: reference, metric: fusion_at_images_mm, at: {rates.camera_time_offset_s: 0.05}}
  - {kind: reference, metric: fusion_mm, at: {rates.tracking_hz: 30}}
  - {kind: reference, metric: fusion_mm, at: {separation_m: 0.2}}
