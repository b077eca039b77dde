# HIDDEN TRUTH of the demo dataset data/demo/stretch_reflex.yaml (armfit_synth --seed 106):
# a stretch reflex: 50 ms after a muscle lengthens faster than 0.05 m/s it pulls back
# (g_r N per m/s of excess speed); strongest in experiment 1's fast biceps stretch.
# The passive parameters and noise are those of data/synthetic/P1.truth.yaml; no
# not-relaxed trial and no marker gaps, so that the hidden effect is the only departure
# from the journal's model. armfit's processing, fit and diagnosis never read this file.
synthetic: true
subject: P1
params:
  b_arm: 0.08    # N m s/rad
  k_m1:  380     # N/m, biceps
  b_m1:  3.6     # N s/m
  k_m2:  40      # N/m, triceps
  b_m2:  4.0     # N s/m
  k_lim: 50      # N m/rad (far above Table 3: with its values the arm swings far past the limit, docs/model.md)
  b_lim: 2.8     # N m s/rad
noise: {marker_sd_mm: 0.3, drift_mm: 3.0, theta0_sd_deg: 1.0}
not_relaxed: null
gaps: 0
effects:
  - {name: stretch_reflex, g_r: 50}
