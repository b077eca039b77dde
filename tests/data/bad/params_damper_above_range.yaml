# dampers are <= 100
subject: X
b_arm: 0.221
k_m1: 380
b_m1: 0.0395
k_m2: 126
b_m2: 1.99
k_lim: 0.0361
b_lim: 100.5
