# A subject with trials and renamed markers. The recording files need not exist: the
# subject loader does not open them.
subject: P9
body: {height: 1.72, mass: 68}
arm: {m_arm: 1.1, d11: 0.045, d12: 0.27, d21: 0.05, d22: 0.25, x1t: 0.11, x2t: 0.125,
      x10: 0.15, x20: 0.155, l_arm: 0.35, d_arm: 0.155, d_load: 0.33, r_arm: 0.037}
limits: {theta_lim1: 2.618, theta_lim2: 0.873}
markers:
  WriA: RadStyl
  WriB: UlnStyl
  ElbOut: ElbIn       # the two elbow markers were swapped in the lab
  ElbIn: ElbOut
  TrigA: "Block 1"
recordings:
  - {file: trials/exp2_0kg_1.csv, experiment: 2, load: 0}
  - file: trials/../trials/exp2_0kg_2.csv
    experiment: 2
    load: 0.0
    exclude: true
    note: "biceps not relaxed (EMG)"
  - {file: ./exp3/1kg.csv, experiment: 3, load: 1, exclude: false, note: kept despite a gap}
  -
    file: /data/armfit/P9/exp1 2kg.csv
    experiment: 1
    load: 2
    note:
fit: {}
