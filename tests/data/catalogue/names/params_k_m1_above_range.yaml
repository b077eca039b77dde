# Bad-input catalogue (cases.txt, "Hardening II"): k_m1 = 5000 N/m, above the valid range [0, 1000]
subject: C1
b_arm: 0.08
k_m1: 5000
b_m1: 3.6
k_m2: 40
b_m2: 4.0
k_lim: 50
b_lim: 2.8
