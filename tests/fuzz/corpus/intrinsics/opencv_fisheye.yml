%YAML:1.0
---
image_width: 1600
image_height: 1200
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 655.5, 0., 799.1, 0., 655.7, 600.2, 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 4
   cols: 1
   dt: d
   data: [ -0.013, 0.021, -0.011, 0.002 ]
