T_H1_C: {t: [0.263, 0.001, -0.9], q_xyzw: [0.5, -0.5, 0.5, 0.5]}
T_H2_C: {t: [-0.263, 0.0, -0.9], q_xyzw: [0.5, 0.5, -0.5, 0.5]}
T_W_B: {t: [1.0, 2.0, 0.0], q_xyzw: [0, 0, 0, 1]}
covariance_H1_C: [1e-6, 0, 0, 0, 0, 0, 0, 1e-6, 0, 0, 0, 0, 0, 0, 1e-6, 0, 0, 0, 0, 0, 0, 1e-6, 0, 0, 0, 0, 0, 0, 1e-6, 0, 0, 0, 0, 0, 0, 1e-6]
samples:
  used: 40
  rejected: 2
  reasons: {degenerate: 2}
method: park-martin
