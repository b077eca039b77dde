# Bad-input catalogue (cases.txt): cut off after three keys
subject: C1
b_arm: 0.08
k_m1: 380
b_m1: 3.6
