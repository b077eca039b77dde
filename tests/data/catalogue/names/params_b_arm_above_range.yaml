# Bad-input catalogue (cases.txt, "Hardening II"): b_arm = 150 N m s/rad, above the valid range [0, 100]
subject: C1
b_arm: 150
k_m1: 380
b_m1: 3.6
k_m2: 40
b_m2: 4.0
k_lim: 50
b_lim: 2.8
