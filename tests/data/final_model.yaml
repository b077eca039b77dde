# A final-model file as the diagnosis writes it (params.final.yaml): seven passive parameters
# and a Coulomb friction term, for the smoke test of simulate (tests/apps_smoke.cmake).
subject: "P1"
b_arm: 0.1        # N m s/rad
k_m1:  207        # N/m
b_m1:  1.5        # N s/m
k_m2:  126        # N/m
b_m2:  1.7        # N s/m
k_lim: 50         # N m/rad
b_lim: 2.8        # N m s/rad
# joint_coulomb_friction: the joint has dry (Coulomb) friction
tau_c:   0.05     # N m
omega_c: 0.05     # rad/s (held fixed by the fit)
