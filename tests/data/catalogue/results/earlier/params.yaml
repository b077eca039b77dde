# an earlier fit (catalogue fixture)
b_arm: 0.1
k_m1: 380
b_m1: 0
k_m2: 48
b_m2: 0
k_lim: 47
b_lim: 8
