# Bad-input catalogue (cases.txt): an infinite spring
subject: C1
b_arm: 0.08
k_m1: 380
b_m1: 3.6
k_m2: 40
b_m2: 4.0
k_lim: -.inf
b_lim: 2.8
