# HIDDEN TRUTH of the demo dataset data/demo/joint_centre_error.yaml (armfit_synth --seed 118):
# the elbow centre the markers give is off the rotation axis by about 9 mm along the humerus
# and 6.5 mm across it (c = e / L_w with L_w = 0.26 m), so the measured angle errs by
# c_u sin(theta) + c_w (0.8 - cos(theta)); the dynamics are not changed.
# The passive parameters and noise are those of data/synthetic/P4.truth.yaml; no
# not-relaxed trial and no marker gaps, so that the hidden effect is the only departure
# from the journal's model. armfit's processing, fit and diagnosis never read this file.
synthetic: true
subject: P4
params:
  b_arm: 0.15    # N m s/rad
  k_m1:  320     # N/m, biceps
  b_m1:  0.4     # N s/m
  k_m2:  35      # N/m, triceps
  b_m2:  0.6     # N s/m
  k_lim: 90      # N m/rad (far above Table 3: with its values the arm swings far past the limit, docs/model.md)
  b_lim: 2.8     # N m s/rad
noise: {marker_sd_mm: 0.3, drift_mm: 3.0, theta0_sd_deg: 1.0}
not_relaxed: null
gaps: 0
effects:
  - {name: joint_centre_error, c_u: 0.035, c_w: -0.025}
