# Bad-input catalogue (cases.txt): a t,theta recording that starts 0.05 s after the release
subject: C1
body: {height: 1.65, mass: 55}
arm: {m_arm: 0.92, d11: 0.045, d12: 0.269, d21: 0.045, d22: 0.240, x1t: 0.100, x2t: 0.123,
      x10: 0.146, x20: 0.155, l_arm: 0.340, d_arm: 0.150, d_load: 0.330, r_arm: 0.035}
limits: {theta_lim1: 2.618, theta_lim2: 0.873}
recordings:
  - {file: ../recordings/angle_late_start.csv, experiment: 2, load: 0}
