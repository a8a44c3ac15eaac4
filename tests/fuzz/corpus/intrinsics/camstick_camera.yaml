width_px: 1600
height_px: 1200
fx_px: 655.6
fy_px: 655.6
cx_px: 799.5
cy_px: 599.5
distortion: [-0.013, 0.021, -0.011, 0.002]
max_incidence_deg: 95
