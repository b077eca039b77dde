# HIDDEN TRUTH of the synthetic-recording generator (armfit_synth) for subject P3.
# The synthetic recordings of data/synthetic/P3/ are simulated with these values; the fit
# must NEVER read this file (it is what a fit of those recordings should find). Not
# measured data: tuned so that the model reproduces the journal's qualitative observations
# (exp. 1 peaks a little inside the extension limit at about 0.4 s and rebounds; exp. 2 is
# a damped pendulum with >= 2 cycles in 2 s; exp. 3 at 0 kg swings to 135-148 deg; still
# moving at 2 s). Format: src/synth/truth_file.hpp. Checked by tests/test_synth.cpp.
# P3 exception: exp. 3 at 0 kg peaks about 155 deg, 5 deg inside the extension limit. P3's
# biceps is slack below ~129 deg and barely stretched at 150 deg (x10 = 155 mm, d11 =
# 37.5 mm), so only b_arm (here at the top of the plausible range) holds back its heavy
# forearm; any b_arm that keeps it below 148 deg leaves exp. 2 with fewer than 2 cycles.
# The stiff triceps (cf. Table 3's 389 N/m for P3) gives exp. 2 its 2 cycles in 2 s.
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
noise:
  marker_sd_mm: 0.3   # white noise per coordinate, every marker
  drift_mm: 3.0       # soft-tissue drift of the arm markers: sinusoid amplitudes 1-3 mm per axis
  theta0_sd_deg: 1.0  # trial-to-trial spread of the resting angle
# The one trial with muscles not fully relaxed: a constant contractile force [N] in the
# muscle that resists the motion (biceps in experiments 1 and 3, triceps in experiment 2).
not_relaxed: {experiment: 3, load: 1, trial: 9, muscle: biceps, force: 15}
# Random marker gaps of 3-15 frames: 2 inside the analysis window (from 0.25 s before the release to 2 s after it) (the trial
# is unusable), 1 outside it (harmless).
gaps: 3
effects: []   # hidden candidate terms (include/armfit/effects.hpp): none; see data/demo/truth/ for truths with one
