# Bad-input catalogue (cases.txt): arm is a number, not a map
subject: C1
body: {height: 1.65, mass: 55}
arm: 0.92
limits: {theta_lim1: 2.618, theta_lim2: 0.873}
recordings:
  - {file: ../../../../data/synthetic/P1/exp2_0kg_t01.csv, experiment: 2, load: 0}
  - {file: ../../../../data/synthetic/P1/exp2_0kg_t02.csv, experiment: 2, load: 0}
