# HIDDEN TRUTH of the demo dataset data/demo/gravity_moment_error.yaml (armfit_synth --seed 111):
# the forearm's gravity moment m_arm d_arm is 0.02 kg m larger than the listed values give.
# The passive parameters and noise are those of data/synthetic/P3.truth.yaml; no
# not-relaxed trial and no marker gaps, so that the hidden effect is the only departure
# from the journal's model. armfit's processing, fit and diagnosis never read this file.
synthetic: true
subject: P3
params:
  b_arm: 0.3     # N m s/rad
  k_m1:  30      # N/m, biceps
  b_m1:  2.5     # N s/m
  k_m2:  380     # N/m, triceps
  b_m2:  1.8     # N s/m
  k_lim: 60      # N m/rad (far above Table 3: with its values the arm swings far past the limit, docs/model.md)
  b_lim: 3.0     # N m s/rad
noise: {marker_sd_mm: 0.3, drift_mm: 3.0, theta0_sd_deg: 1.0}
not_relaxed: null
gaps: 0
effects:
  - {name: gravity_moment_error, dmd: 0.02}
