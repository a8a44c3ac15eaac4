cam0:
  camera_model: pinhole
  distortion_model: equidistant
  intrinsics: [655.5, 655.7, 799.1, 600.2]
  distortion_coeffs: [-0.013, 0.021, -0.011, 0.002]
  resolution: [1600, 1200]
  rostopic: /cam0/image_raw
  cam_overlaps: []
