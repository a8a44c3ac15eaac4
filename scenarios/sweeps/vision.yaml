# Vision: how do distance, viewing angle and turbidity change the target pose T_C_B, and
# how far is the oracle (the scenario's 1 mm, 0.1 deg noise) from rendered and detected
# images? The paper camera's 1600 x 1200 px (at half that resolution the 10 cm markers
# are too small to decode beyond 0.5 m), supersampling 1 and 6 s runs (46 images) so
# that it finishes in minutes.
# The viewing direction's z component sets its elevation above the target floor's
# diagonal: 0.3, 0.8, 2.0 -> 12, 29, 55 deg.
# Run: camstick sweep scenarios/sweeps/vision.yaml --out results/sweeps/vision
name: vision
question: How do distance, viewing angle and turbidity change the target pose, oracle against rendered?
scenario: ../vision_accuracy.yaml
set: {datasets.count: 1, datasets.durations_s: [6], render.supersampling: 1, vision.profile: oracle, vision.translation_sigma_m: 0.001,
      vision.rotation_sigma_deg: 0.1}
seed: 31
seeds: 2
pipeline: {vision: rendered}
axes:
  - {key: pipeline.vision, values: [oracle, rendered]}
  - {name: distance_m, keys: [motion.distance_range_m.0, motion.distance_range_m.1], factors: [0.9, 1.1],
     values: [0.5, 0.8, 1.2]}
  - {key: motion.view_direction_B.2, values: [0.3, 0.8, 2.0]}
  - {key: render.water.preset, values: [air, clear, dyed_scattering]}
metrics: [target_pose_rate, target_pose_mm, target_pose_deg]
findings:
  - {kind: reference, metric: target_pose_mm, at: {pipeline.vision: rendered}}
  - {kind: best, metric: target_pose_mm, where: {pipeline.vision: rendered}}
