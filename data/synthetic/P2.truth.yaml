# HIDDEN TRUTH of the synthetic-recording generator (armfit_synth) for subject P2.
# The synthetic recordings of data/synthetic/P2/ are simulated with these values; the fit
# must NEVER read this file (it is what a fit of those recordings should find). Not
# measured data: tuned so that the model reproduces the journal's qualitative observations
# (exp. 1 peaks a little inside the extension limit at about 0.4 s and rebounds; exp. 2 is
# a damped pendulum with >= 2 cycles in 2 s; exp. 3 at 0 kg swings to 135-148 deg; still
# moving at 2 s). Format: src/synth/truth_file.hpp. Checked by tests/test_synth.cpp.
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
noise:
  marker_sd_mm: 0.3   # white noise per coordinate, every marker
  drift_mm: 3.0       # soft-tissue drift of the arm markers: sinusoid amplitudes 1-3 mm per axis
  theta0_sd_deg: 1.0  # trial-to-trial spread of the resting angle
# The one trial with muscles not fully relaxed: a constant contractile force [N] in the
# muscle that resists the motion (biceps in experiments 1 and 3, triceps in experiment 2).
not_relaxed: {experiment: 2, load: 1, trial: 7, muscle: triceps, force: 12}
# Random marker gaps of 3-15 frames: 2 inside the analysis window (from 0.25 s before the release to 2 s after it) (the trial
# is unusable), 1 outside it (harmless).
gaps: 3
effects: []   # hidden candidate terms (include/armfit/effects.hpp): none; see data/demo/truth/ for truths with one
