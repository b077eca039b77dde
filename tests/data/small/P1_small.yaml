# A small subject for the valgrind run (tests/hardening.cmake): P1's anthropometry and five
# of its synthetic recordings, fitted in experiments 2 and 3 at 0 kg, nothing held out.
subject: P1_small
body: {height: 1.65, mass: 55}
arm: {m_arm: 0.92, d11: 0.045, d12: 0.269, d21: 0.045, d22: 0.240, x1t: 0.100, x2t: 0.123,
      x10: 0.146, x20: 0.155, l_arm: 0.340, d_arm: 0.150, d_load: 0.330, r_arm: 0.035,
      J: {0: 0.0279, 1: 0.133, 2: 0.246}}
limits: {theta_lim1: 2.618, theta_lim2: 0.873}
fit: {experiments: [2, 3], loads: [0], validation: {experiments: []}}
recordings:
  - {file: ../../../data/synthetic/P1/exp2_0kg_t01.csv, experiment: 2, load: 0}
  - {file: ../../../data/synthetic/P1/exp2_0kg_t02.csv, experiment: 2, load: 0}
  - {file: ../../../data/synthetic/P1/exp3_0kg_t01.csv, experiment: 3, load: 0}
  - {file: ../../../data/synthetic/P1/exp3_0kg_t02.csv, experiment: 3, load: 0}   # not relaxed: left out
  - {file: ../../../data/synthetic/P1/exp3_0kg_t03.csv, experiment: 3, load: 0}
