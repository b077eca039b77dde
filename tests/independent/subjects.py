"""Anthropometry of the journal's four subjects (Table 2, mm converted to m) and the
published fit (Table 3), used to write subject files and to draw true passive parameters.

J is not taken from Table 2: its listed values disagree with eq. 12 for P1, P2 and P4, and
the simulator computes J by eq. 12; the subject files leave J out so that armfit uses eq. 12
as well (a listed J would otherwise be an inertia error hidden in every protocol).
"""

TABLE2 = {
    "P1": dict(height=1.65, mass=55, m_arm=0.92, d11=0.045, d12=0.269, d21=0.045, d22=0.240,
               x1t=0.100, x2t=0.123, x10=0.146, x20=0.155, l_arm=0.340, d_arm=0.150,
               d_load=0.330, r_arm=0.035),
    "P2": dict(height=1.75, mass=74, m_arm=1.28, d11=0.050, d12=0.285, d21=0.050, d22=0.255,
               x1t=0.116, x2t=0.130, x10=0.150, x20=0.161, l_arm=0.370, d_arm=0.163,
               d_load=0.360, r_arm=0.039),
    "P3": dict(height=1.80, mass=75, m_arm=1.88, d11=0.0375, d12=0.250, d21=0.055, d22=0.248,
               x1t=0.120, x2t=0.135, x10=0.155, x20=0.140, l_arm=0.380, d_arm=0.168,
               d_load=0.330, r_arm=0.040),
    "P4": dict(height=1.70, mass=54, m_arm=0.96, d11=0.045, d12=0.275, d21=0.050, d22=0.248,
               x1t=0.112, x2t=0.126, x10=0.145, x20=0.156, l_arm=0.340, d_arm=0.152,
               d_load=0.292, r_arm=0.035),
}

TABLE3 = {
    "P1": dict(b_arm=0.221, k_m1=207, b_m1=0.0395, k_m2=126, b_m2=1.99, k_lim=0.0361, b_lim=6.00e-3),
    "P2": dict(b_arm=0.285, k_m1=218, b_m1=0.188, k_m2=148, b_m2=0.192, k_lim=0.0436, b_lim=0.306),
    "P3": dict(b_arm=0.114, k_m1=21.4, b_m1=0.920, k_m2=389, b_m2=5.88, k_lim=2.33, b_lim=0.0733),
    "P4": dict(b_arm=0.126, k_m1=41.4, b_m1=0.110, k_m2=0.419, b_m2=4.57, k_lim=1.13e-6, b_lim=0.0106),
}

# Joint limits of the journal (sec. 6), the same for every subject [rad].
THETA_LIM1 = 2.618   # extension
THETA_LIM2 = 0.873   # flexion
