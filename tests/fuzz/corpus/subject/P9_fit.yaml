# A subject with every key of the fit section, none at its default.
subject: P9
body: {height: 1.72, mass: 68}
arm: {m_arm: 1.1, d11: 0.045, d12: 0.27, d21: 0.05, d22: 0.25, x1t: 0.11, x2t: 0.125,
      x10: 0.15, x20: 0.155, l_arm: 0.35, d_arm: 0.155, d_load: 0.33, r_arm: 0.037}
limits: {theta_lim1: 2.618, theta_lim2: 0.873}
model: {muscle_torque_sign: consistent}
fit:
  experiments: [3, 1]
  loads: [2, 0.5, -0]
  window: 1.5
  weight_by_spread: True
  validation: {experiments: [2], window: 0.25}
  earlier_fit: ../fits/./P9.table3.yaml   # need not exist: the loader does not open it
  algorithm: subplex
  muscle_torque_sign: as_printed
