# HIDDEN TRUTH of the demo dataset data/demo/inertia_error.yaml (armfit_synth --seed 110):
# the forearm's own moment of inertia (eq. 12's cylinder) is 6 % larger; the hand load's part is exact.
# The passive parameters and noise are those of data/synthetic/P2.truth.yaml; no
# not-relaxed trial and no marker gaps, so that the hidden effect is the only departure
# from the journal's model. armfit's processing, fit and diagnosis never read this file.
synthetic: true
subject: P2
params:
  b_arm: 0.21    # N m s/rad
  k_m1:  360     # N/m, biceps
  b_m1:  1.1     # N s/m
  k_m2:  25      # N/m, triceps
  b_m2:  1.2     # N s/m
  k_lim: 65      # N m/rad (far above Table 3: with its values the arm swings far past the limit, docs/model.md)
  b_lim: 2.9     # N m s/rad
noise: {marker_sd_mm: 0.3, drift_mm: 3.0, theta0_sd_deg: 1.0}
not_relaxed: null
gaps: 0
effects:
  - {name: inertia_error, c_J_forearm: 0.06}
