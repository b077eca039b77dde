# Bad-input catalogue (cases.txt, "Hardening II"): data/synthetic/P1.truth.yaml with k_m1 = 5000 N/m, above the valid range
synthetic: true
subject: P1
params:
  b_arm: 0.08    # N m s/rad
  k_m1:  5000    # N/m, biceps: above the range
  b_m1:  3.6     # N s/m
  k_m2:  40      # N/m, triceps
  b_m2:  4.0     # N s/m
  k_lim: 50      # N m/rad (far above Table 3: with its values the arm swings far past the limit, model-notes.md)
  b_lim: 2.8     # N m s/rad
noise:
  marker_sd_mm: 0.3   # white noise per coordinate, every marker
  drift_mm: 3.0       # soft-tissue drift of the arm markers: sinusoid amplitudes 1-3 mm per axis
  theta0_sd_deg: 1.0  # trial-to-trial spread of the resting angle
# The one trial with muscles not fully relaxed: a constant contractile force [N] in the
# muscle that resists the motion (biceps in experiments 1 and 3, triceps in experiment 2).
not_relaxed: {experiment: 3, load: 0, trial: 2, muscle: biceps, force: 10}
# Random marker gaps of 3-15 frames: 2 inside the analysis window (from 0.25 s before the release to 2 s after it) (the trial
# is unusable), 1 outside it (harmless).
gaps: 3
effects: []   # hidden candidate terms (include/armfit/effects.hpp): none; see data/demo/truth/ for truths with one
