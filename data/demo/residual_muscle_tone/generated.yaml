# Manifest of a synthetic protocol written by armfit_synth: what each recording holds
# (release instant, resting angle, faults). Like the truth file it is the generator's
# hidden side: the fit must never read it.
synthetic: true
subject: P4
subject_file: "data/demo/residual_muscle_tone.yaml"
truth_file: "data/demo/truth/residual_muscle_tone.truth.yaml"
seed: 109
rate_hz: 200
frames: 2000        # per trial; frame k at (k - 1) / rate_hz
qc_window: 2      # s after the release: a gap here spoils the trial
format: angle      # t,theta files: 0.5 s of rest before the detected release, 2.5 s after
effects: [residual_muscle_tone]  # hidden, see the truth file
trials:
  - file: exp1_0kg_t01.csv
    experiment: 1
    load: 0                    # kg
    trial: 1
    release_time: 4.751919     # s after frame 1
    release_frame: 952         # first frame at or after the release
    theta0: 1.591703           # rad (91.20 deg), resting angle
    trigger_accel: 20.120      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t02.csv
    experiment: 1
    load: 0                    # kg
    trial: 2
    release_time: 4.927127     # s after frame 1
    release_frame: 987         # first frame at or after the release
    theta0: 1.571249           # rad (90.03 deg), resting angle
    trigger_accel: 17.236      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t03.csv
    experiment: 1
    load: 0                    # kg
    trial: 3
    release_time: 3.313152     # s after frame 1
    release_frame: 664         # first frame at or after the release
    theta0: 1.538764           # rad (88.16 deg), resting angle
    trigger_accel: 24.250      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t04.csv
    experiment: 1
    load: 0                    # kg
    trial: 4
    release_time: 4.244057     # s after frame 1
    release_frame: 850         # first frame at or after the release
    theta0: 1.541049           # rad (88.30 deg), resting angle
    trigger_accel: 15.388      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t05.csv
    experiment: 1
    load: 0                    # kg
    trial: 5
    release_time: 0.969872     # s after frame 1
    release_frame: 195         # first frame at or after the release
    theta0: 1.554184           # rad (89.05 deg), resting angle
    trigger_accel: 17.591      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t06.csv
    experiment: 1
    load: 1                    # kg
    trial: 6
    release_time: 3.337530     # s after frame 1
    release_frame: 669         # first frame at or after the release
    theta0: 1.578832           # rad (90.46 deg), resting angle
    trigger_accel: 18.514      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t07.csv
    experiment: 1
    load: 1                    # kg
    trial: 7
    release_time: 3.298992     # s after frame 1
    release_frame: 661         # first frame at or after the release
    theta0: 1.576531           # rad (90.33 deg), resting angle
    trigger_accel: 19.577      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t08.csv
    experiment: 1
    load: 1                    # kg
    trial: 8
    release_time: 3.008979     # s after frame 1
    release_frame: 603         # first frame at or after the release
    theta0: 1.579436           # rad (90.49 deg), resting angle
    trigger_accel: 20.936      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t09.csv
    experiment: 1
    load: 1                    # kg
    trial: 9
    release_time: 0.737938     # s after frame 1
    release_frame: 149         # first frame at or after the release
    theta0: 1.564371           # rad (89.63 deg), resting angle
    trigger_accel: 21.757      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t10.csv
    experiment: 1
    load: 1                    # kg
    trial: 10
    release_time: 3.127098     # s after frame 1
    release_frame: 627         # first frame at or after the release
    theta0: 1.582124           # rad (90.65 deg), resting angle
    trigger_accel: 17.588      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_2kg_t11.csv
    experiment: 1
    load: 2                    # kg
    trial: 11
    release_time: 3.240039     # s after frame 1
    release_frame: 650         # first frame at or after the release
    theta0: 1.576126           # rad (90.31 deg), resting angle
    trigger_accel: 16.989      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_2kg_t12.csv
    experiment: 1
    load: 2                    # kg
    trial: 12
    release_time: 4.739430     # s after frame 1
    release_frame: 949         # first frame at or after the release
    theta0: 1.560758           # rad (89.42 deg), resting angle
    trigger_accel: 20.575      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_2kg_t13.csv
    experiment: 1
    load: 2                    # kg
    trial: 13
    release_time: 2.151044     # s after frame 1
    release_frame: 432         # first frame at or after the release
    theta0: 1.572112           # rad (90.08 deg), resting angle
    trigger_accel: 20.088      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t14.csv
    experiment: 1
    load: 0                    # kg
    trial: 14
    release_time: 1.031908     # s after frame 1
    release_frame: 208         # first frame at or after the release
    theta0: 1.564638           # rad (89.65 deg), resting angle
    trigger_accel: 16.792      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t15.csv
    experiment: 1
    load: 0                    # kg
    trial: 15
    release_time: 3.871097     # s after frame 1
    release_frame: 776         # first frame at or after the release
    theta0: 1.547181           # rad (88.65 deg), resting angle
    trigger_accel: 20.787      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t16.csv
    experiment: 1
    load: 0                    # kg
    trial: 16
    release_time: 2.331545     # s after frame 1
    release_frame: 468         # first frame at or after the release
    theta0: 1.571328           # rad (90.03 deg), resting angle
    trigger_accel: 20.179      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t01.csv
    experiment: 2
    load: 0                    # kg
    trial: 1
    release_time: 1.132297     # s after frame 1
    release_frame: 228         # first frame at or after the release
    theta0: 2.622751           # rad (150.27 deg), resting angle
    trigger_accel: 24.189      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t02.csv
    experiment: 2
    load: 0                    # kg
    trial: 2
    release_time: 1.299826     # s after frame 1
    release_frame: 261         # first frame at or after the release
    theta0: 2.646059           # rad (151.61 deg), resting angle
    trigger_accel: 17.236      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t03.csv
    experiment: 2
    load: 0                    # kg
    trial: 3
    release_time: 1.009593     # s after frame 1
    release_frame: 203         # first frame at or after the release
    theta0: 2.574049           # rad (147.48 deg), resting angle
    trigger_accel: 15.746      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t04.csv
    experiment: 2
    load: 0                    # kg
    trial: 4
    release_time: 1.315165     # s after frame 1
    release_frame: 265         # first frame at or after the release
    theta0: 2.635531           # rad (151.00 deg), resting angle
    trigger_accel: 24.527      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t05.csv
    experiment: 2
    load: 0                    # kg
    trial: 5
    release_time: 4.117143     # s after frame 1
    release_frame: 825         # first frame at or after the release
    theta0: 2.616999           # rad (149.94 deg), resting angle
    trigger_accel: 17.024      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t06.csv
    experiment: 2
    load: 1                    # kg
    trial: 6
    release_time: 3.276234     # s after frame 1
    release_frame: 657         # first frame at or after the release
    theta0: 2.620111           # rad (150.12 deg), resting angle
    trigger_accel: 15.567      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t07.csv
    experiment: 2
    load: 1                    # kg
    trial: 7
    release_time: 3.131047     # s after frame 1
    release_frame: 628         # first frame at or after the release
    theta0: 2.605207           # rad (149.27 deg), resting angle
    trigger_accel: 22.556      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t08.csv
    experiment: 2
    load: 1                    # kg
    trial: 8
    release_time: 1.887311     # s after frame 1
    release_frame: 379         # first frame at or after the release
    theta0: 2.617480           # rad (149.97 deg), resting angle
    trigger_accel: 20.012      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t09.csv
    experiment: 2
    load: 1                    # kg
    trial: 9
    release_time: 0.884401     # s after frame 1
    release_frame: 178         # first frame at or after the release
    theta0: 2.629726           # rad (150.67 deg), resting angle
    trigger_accel: 17.908      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t10.csv
    experiment: 2
    load: 1                    # kg
    trial: 10
    release_time: 2.320087     # s after frame 1
    release_frame: 466         # first frame at or after the release
    theta0: 2.619584           # rad (150.09 deg), resting angle
    trigger_accel: 15.791      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_2kg_t11.csv
    experiment: 2
    load: 2                    # kg
    trial: 11
    release_time: 2.400277     # s after frame 1
    release_frame: 482         # first frame at or after the release
    theta0: 2.625962           # rad (150.46 deg), resting angle
    trigger_accel: 24.278      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_2kg_t12.csv
    experiment: 2
    load: 2                    # kg
    trial: 12
    release_time: 4.943355     # s after frame 1
    release_frame: 990         # first frame at or after the release
    theta0: 2.594014           # rad (148.63 deg), resting angle
    trigger_accel: 20.556      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_2kg_t13.csv
    experiment: 2
    load: 2                    # kg
    trial: 13
    release_time: 3.086406     # s after frame 1
    release_frame: 619         # first frame at or after the release
    theta0: 2.643395           # rad (151.46 deg), resting angle
    trigger_accel: 21.052      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t14.csv
    experiment: 2
    load: 0                    # kg
    trial: 14
    release_time: 3.585475     # s after frame 1
    release_frame: 719         # first frame at or after the release
    theta0: 2.604615           # rad (149.23 deg), resting angle
    trigger_accel: 18.806      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t15.csv
    experiment: 2
    load: 0                    # kg
    trial: 15
    release_time: 4.205383     # s after frame 1
    release_frame: 843         # first frame at or after the release
    theta0: 2.630587           # rad (150.72 deg), resting angle
    trigger_accel: 21.659      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t16.csv
    experiment: 2
    load: 0                    # kg
    trial: 16
    release_time: 3.087995     # s after frame 1
    release_frame: 619         # first frame at or after the release
    theta0: 2.613277           # rad (149.73 deg), resting angle
    trigger_accel: 23.564      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t01.csv
    experiment: 3
    load: 0                    # kg
    trial: 1
    release_time: 2.017555     # s after frame 1
    release_frame: 405         # first frame at or after the release
    theta0: 0.805616           # rad (46.16 deg), resting angle
    trigger_accel: 20.972      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t02.csv
    experiment: 3
    load: 0                    # kg
    trial: 2
    release_time: 2.268151     # s after frame 1
    release_frame: 455         # first frame at or after the release
    theta0: 0.778492           # rad (44.60 deg), resting angle
    trigger_accel: 23.274      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t03.csv
    experiment: 3
    load: 0                    # kg
    trial: 3
    release_time: 4.664814     # s after frame 1
    release_frame: 934         # first frame at or after the release
    theta0: 0.771790           # rad (44.22 deg), resting angle
    trigger_accel: 22.090      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t04.csv
    experiment: 3
    load: 0                    # kg
    trial: 4
    release_time: 1.296989     # s after frame 1
    release_frame: 261         # first frame at or after the release
    theta0: 0.774354           # rad (44.37 deg), resting angle
    trigger_accel: 18.624      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t05.csv
    experiment: 3
    load: 0                    # kg
    trial: 5
    release_time: 2.537834     # s after frame 1
    release_frame: 509         # first frame at or after the release
    theta0: 0.792730           # rad (45.42 deg), resting angle
    trigger_accel: 22.828      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t06.csv
    experiment: 3
    load: 1                    # kg
    trial: 6
    release_time: 2.735253     # s after frame 1
    release_frame: 549         # first frame at or after the release
    theta0: 0.789874           # rad (45.26 deg), resting angle
    trigger_accel: 22.579      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t07.csv
    experiment: 3
    load: 1                    # kg
    trial: 7
    release_time: 2.888624     # s after frame 1
    release_frame: 579         # first frame at or after the release
    theta0: 0.789203           # rad (45.22 deg), resting angle
    trigger_accel: 16.897      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t08.csv
    experiment: 3
    load: 1                    # kg
    trial: 8
    release_time: 1.961979     # s after frame 1
    release_frame: 394         # first frame at or after the release
    theta0: 0.769953           # rad (44.12 deg), resting angle
    trigger_accel: 24.624      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t09.csv
    experiment: 3
    load: 1                    # kg
    trial: 9
    release_time: 3.089870     # s after frame 1
    release_frame: 619         # first frame at or after the release
    theta0: 0.803921           # rad (46.06 deg), resting angle
    trigger_accel: 16.881      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t10.csv
    experiment: 3
    load: 1                    # kg
    trial: 10
    release_time: 3.587282     # s after frame 1
    release_frame: 719         # first frame at or after the release
    theta0: 0.794255           # rad (45.51 deg), resting angle
    trigger_accel: 17.991      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_2kg_t11.csv
    experiment: 3
    load: 2                    # kg
    trial: 11
    release_time: 3.416503     # s after frame 1
    release_frame: 685         # first frame at or after the release
    theta0: 0.762993           # rad (43.72 deg), resting angle
    trigger_accel: 23.697      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_2kg_t12.csv
    experiment: 3
    load: 2                    # kg
    trial: 12
    release_time: 2.997772     # s after frame 1
    release_frame: 601         # first frame at or after the release
    theta0: 0.773109           # rad (44.30 deg), resting angle
    trigger_accel: 16.049      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_2kg_t13.csv
    experiment: 3
    load: 2                    # kg
    trial: 13
    release_time: 4.509652     # s after frame 1
    release_frame: 903         # first frame at or after the release
    theta0: 0.783814           # rad (44.91 deg), resting angle
    trigger_accel: 23.392      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t14.csv
    experiment: 3
    load: 0                    # kg
    trial: 14
    release_time: 1.838623     # s after frame 1
    release_frame: 369         # first frame at or after the release
    theta0: 0.805550           # rad (46.15 deg), resting angle
    trigger_accel: 20.362      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t15.csv
    experiment: 3
    load: 0                    # kg
    trial: 15
    release_time: 2.231084     # s after frame 1
    release_frame: 448         # first frame at or after the release
    theta0: 0.787208           # rad (45.10 deg), resting angle
    trigger_accel: 15.543      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t16.csv
    experiment: 3
    load: 0                    # kg
    trial: 16
    release_time: 1.992060     # s after frame 1
    release_frame: 400         # first frame at or after the release
    theta0: 0.779426           # rad (44.66 deg), resting angle
    trigger_accel: 16.347      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
