# springs are <= 1000 N/m (the fit could never reach 1e4)
subject: X
b_arm: 0.221
k_m1: 1e4
b_m1: 0.0395
k_m2: 126
b_m2: 1.99
k_lim: 0.0361
b_lim: 6.00e-3
