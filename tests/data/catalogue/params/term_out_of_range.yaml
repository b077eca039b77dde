# Bad-input catalogue (cases.txt): a final-model file whose friction torque is out of its range
subject: C1
b_arm: 0.08
k_m1: 380
b_m1: 3.6
k_m2: 40
b_m2: 4.0
k_lim: 50
b_lim: 2.8
tau_c: 5
