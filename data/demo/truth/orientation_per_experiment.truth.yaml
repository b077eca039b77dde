# HIDDEN TRUTH of the demo dataset data/demo/orientation_per_experiment.yaml (armfit_synth --seed 117):
# the upper arm's orientation error differs between the experiments, each posture set up
# separately: +0.03 rad (1.7 deg) in experiment 1, -0.02 rad in experiment 2, +0.015 rad in
# experiment 3. The passive parameters and noise are those of data/synthetic/P4.truth.yaml;
# no not-relaxed trial and no marker gaps, so that the hidden effect is the only departure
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
  - {name: orientation_per_experiment, phi_exp1: 0.03, phi_exp2: -0.02, phi_exp3: 0.015}
