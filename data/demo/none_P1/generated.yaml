# Manifest of a synthetic protocol written by armfit_synth: what each recording holds
# (release instant, resting angle, faults). Like the truth file it is the generator's
# hidden side: the fit must never read it.
synthetic: true
subject: P1
subject_file: "data/demo/none_P1.yaml"
truth_file: "data/demo/truth/none_P1.truth.yaml"
seed: 101
rate_hz: 200
frames: 2000        # per trial; frame k at (k - 1) / rate_hz
qc_window: 2      # s after the release: a gap here spoils the trial
format: angle      # t,theta files: 0.5 s of rest before the detected release, 2.5 s after
trials:
  - file: exp1_0kg_t01.csv
    experiment: 1
    load: 0                    # kg
    trial: 1
    release_time: 1.926160     # s after frame 1
    release_frame: 387         # first frame at or after the release
    theta0: 1.589061           # rad (91.05 deg), resting angle
    trigger_accel: 23.596      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t02.csv
    experiment: 1
    load: 0                    # kg
    trial: 2
    release_time: 4.205829     # s after frame 1
    release_frame: 843         # first frame at or after the release
    theta0: 1.537933           # rad (88.12 deg), resting angle
    trigger_accel: 18.793      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t03.csv
    experiment: 1
    load: 0                    # kg
    trial: 3
    release_time: 1.785081     # s after frame 1
    release_frame: 359         # first frame at or after the release
    theta0: 1.544882           # rad (88.52 deg), resting angle
    trigger_accel: 15.071      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t04.csv
    experiment: 1
    load: 0                    # kg
    trial: 4
    release_time: 3.551258     # s after frame 1
    release_frame: 712         # first frame at or after the release
    theta0: 1.580550           # rad (90.56 deg), resting angle
    trigger_accel: 17.766      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t05.csv
    experiment: 1
    load: 0                    # kg
    trial: 5
    release_time: 2.540103     # s after frame 1
    release_frame: 510         # first frame at or after the release
    theta0: 1.575444           # rad (90.27 deg), resting angle
    trigger_accel: 20.165      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t06.csv
    experiment: 1
    load: 1                    # kg
    trial: 6
    release_time: 2.327814     # s after frame 1
    release_frame: 467         # first frame at or after the release
    theta0: 1.568894           # rad (89.89 deg), resting angle
    trigger_accel: 15.569      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t07.csv
    experiment: 1
    load: 1                    # kg
    trial: 7
    release_time: 1.571977     # s after frame 1
    release_frame: 316         # first frame at or after the release
    theta0: 1.557352           # rad (89.23 deg), resting angle
    trigger_accel: 17.328      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t08.csv
    experiment: 1
    load: 1                    # kg
    trial: 8
    release_time: 3.411797     # s after frame 1
    release_frame: 684         # first frame at or after the release
    theta0: 1.572472           # rad (90.10 deg), resting angle
    trigger_accel: 20.191      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t09.csv
    experiment: 1
    load: 1                    # kg
    trial: 9
    release_time: 1.039235     # s after frame 1
    release_frame: 209         # first frame at or after the release
    theta0: 1.568185           # rad (89.85 deg), resting angle
    trigger_accel: 19.504      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t10.csv
    experiment: 1
    load: 1                    # kg
    trial: 10
    release_time: 2.917555     # s after frame 1
    release_frame: 585         # first frame at or after the release
    theta0: 1.571755           # rad (90.05 deg), resting angle
    trigger_accel: 24.670      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_2kg_t11.csv
    experiment: 1
    load: 2                    # kg
    trial: 11
    release_time: 2.131494     # s after frame 1
    release_frame: 428         # first frame at or after the release
    theta0: 1.556776           # rad (89.20 deg), resting angle
    trigger_accel: 22.038      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_2kg_t12.csv
    experiment: 1
    load: 2                    # kg
    trial: 12
    release_time: 4.346676     # s after frame 1
    release_frame: 871         # first frame at or after the release
    theta0: 1.603965           # rad (91.90 deg), resting angle
    trigger_accel: 20.696      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_2kg_t13.csv
    experiment: 1
    load: 2                    # kg
    trial: 13
    release_time: 0.951690     # s after frame 1
    release_frame: 192         # first frame at or after the release
    theta0: 1.543231           # rad (88.42 deg), resting angle
    trigger_accel: 15.315      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t14.csv
    experiment: 1
    load: 0                    # kg
    trial: 14
    release_time: 3.478388     # s after frame 1
    release_frame: 697         # first frame at or after the release
    theta0: 1.573536           # rad (90.16 deg), resting angle
    trigger_accel: 17.765      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t15.csv
    experiment: 1
    load: 0                    # kg
    trial: 15
    release_time: 2.874283     # s after frame 1
    release_frame: 576         # first frame at or after the release
    theta0: 1.574743           # rad (90.23 deg), resting angle
    trigger_accel: 15.624      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t16.csv
    experiment: 1
    load: 0                    # kg
    trial: 16
    release_time: 4.948365     # s after frame 1
    release_frame: 991         # first frame at or after the release
    theta0: 1.570765           # rad (90.00 deg), resting angle
    trigger_accel: 15.075      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t01.csv
    experiment: 2
    load: 0                    # kg
    trial: 1
    release_time: 1.163693     # s after frame 1
    release_frame: 234         # first frame at or after the release
    theta0: 2.621873           # rad (150.22 deg), resting angle
    trigger_accel: 19.026      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t02.csv
    experiment: 2
    load: 0                    # kg
    trial: 2
    release_time: 3.956986     # s after frame 1
    release_frame: 793         # first frame at or after the release
    theta0: 2.592059           # rad (148.51 deg), resting angle
    trigger_accel: 24.980      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t03.csv
    experiment: 2
    load: 0                    # kg
    trial: 3
    release_time: 4.646041     # s after frame 1
    release_frame: 931         # first frame at or after the release
    theta0: 2.608242           # rad (149.44 deg), resting angle
    trigger_accel: 16.850      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t04.csv
    experiment: 2
    load: 0                    # kg
    trial: 4
    release_time: 4.220200     # s after frame 1
    release_frame: 846         # first frame at or after the release
    theta0: 2.607448           # rad (149.40 deg), resting angle
    trigger_accel: 15.513      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t05.csv
    experiment: 2
    load: 0                    # kg
    trial: 5
    release_time: 4.980426     # s after frame 1
    release_frame: 998         # first frame at or after the release
    theta0: 2.625312           # rad (150.42 deg), resting angle
    trigger_accel: 16.826      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t06.csv
    experiment: 2
    load: 1                    # kg
    trial: 6
    release_time: 3.036545     # s after frame 1
    release_frame: 609         # first frame at or after the release
    theta0: 2.640900           # rad (151.31 deg), resting angle
    trigger_accel: 15.185      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t07.csv
    experiment: 2
    load: 1                    # kg
    trial: 7
    release_time: 2.859071     # s after frame 1
    release_frame: 573         # first frame at or after the release
    theta0: 2.629798           # rad (150.68 deg), resting angle
    trigger_accel: 19.891      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t08.csv
    experiment: 2
    load: 1                    # kg
    trial: 8
    release_time: 0.969752     # s after frame 1
    release_frame: 195         # first frame at or after the release
    theta0: 2.613961           # rad (149.77 deg), resting angle
    trigger_accel: 23.790      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t09.csv
    experiment: 2
    load: 1                    # kg
    trial: 9
    release_time: 2.415014     # s after frame 1
    release_frame: 485         # first frame at or after the release
    theta0: 2.634823           # rad (150.96 deg), resting angle
    trigger_accel: 15.585      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t10.csv
    experiment: 2
    load: 1                    # kg
    trial: 10
    release_time: 1.318470     # s after frame 1
    release_frame: 265         # first frame at or after the release
    theta0: 2.636108           # rad (151.04 deg), resting angle
    trigger_accel: 20.065      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_2kg_t11.csv
    experiment: 2
    load: 2                    # kg
    trial: 11
    release_time: 1.108722     # s after frame 1
    release_frame: 223         # first frame at or after the release
    theta0: 2.604248           # rad (149.21 deg), resting angle
    trigger_accel: 23.606      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_2kg_t12.csv
    experiment: 2
    load: 2                    # kg
    trial: 12
    release_time: 1.647227     # s after frame 1
    release_frame: 331         # first frame at or after the release
    theta0: 2.581869           # rad (147.93 deg), resting angle
    trigger_accel: 16.768      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_2kg_t13.csv
    experiment: 2
    load: 2                    # kg
    trial: 13
    release_time: 2.385206     # s after frame 1
    release_frame: 479         # first frame at or after the release
    theta0: 2.610607           # rad (149.58 deg), resting angle
    trigger_accel: 24.653      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t14.csv
    experiment: 2
    load: 0                    # kg
    trial: 14
    release_time: 1.150804     # s after frame 1
    release_frame: 232         # first frame at or after the release
    theta0: 2.632413           # rad (150.83 deg), resting angle
    trigger_accel: 23.161      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t15.csv
    experiment: 2
    load: 0                    # kg
    trial: 15
    release_time: 4.735449     # s after frame 1
    release_frame: 949         # first frame at or after the release
    theta0: 2.576774           # rad (147.64 deg), resting angle
    trigger_accel: 16.571      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t16.csv
    experiment: 2
    load: 0                    # kg
    trial: 16
    release_time: 4.301685     # s after frame 1
    release_frame: 862         # first frame at or after the release
    theta0: 2.618626           # rad (150.04 deg), resting angle
    trigger_accel: 18.266      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t01.csv
    experiment: 3
    load: 0                    # kg
    trial: 1
    release_time: 1.550926     # s after frame 1
    release_frame: 312         # first frame at or after the release
    theta0: 0.795805           # rad (45.60 deg), resting angle
    trigger_accel: 16.624      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t02.csv
    experiment: 3
    load: 0                    # kg
    trial: 2
    release_time: 0.562060     # s after frame 1
    release_frame: 114         # first frame at or after the release
    theta0: 0.790356           # rad (45.28 deg), resting angle
    trigger_accel: 21.303      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t03.csv
    experiment: 3
    load: 0                    # kg
    trial: 3
    release_time: 1.769622     # s after frame 1
    release_frame: 355         # first frame at or after the release
    theta0: 0.768133           # rad (44.01 deg), resting angle
    trigger_accel: 21.676      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t04.csv
    experiment: 3
    load: 0                    # kg
    trial: 4
    release_time: 1.078610     # s after frame 1
    release_frame: 217         # first frame at or after the release
    theta0: 0.789465           # rad (45.23 deg), resting angle
    trigger_accel: 24.167      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t05.csv
    experiment: 3
    load: 0                    # kg
    trial: 5
    release_time: 3.367336     # s after frame 1
    release_frame: 675         # first frame at or after the release
    theta0: 0.777454           # rad (44.54 deg), resting angle
    trigger_accel: 16.287      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t06.csv
    experiment: 3
    load: 1                    # kg
    trial: 6
    release_time: 1.769477     # s after frame 1
    release_frame: 355         # first frame at or after the release
    theta0: 0.787157           # rad (45.10 deg), resting angle
    trigger_accel: 17.014      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t07.csv
    experiment: 3
    load: 1                    # kg
    trial: 7
    release_time: 2.633140     # s after frame 1
    release_frame: 528         # first frame at or after the release
    theta0: 0.753612           # rad (43.18 deg), resting angle
    trigger_accel: 16.222      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t08.csv
    experiment: 3
    load: 1                    # kg
    trial: 8
    release_time: 3.129936     # s after frame 1
    release_frame: 627         # first frame at or after the release
    theta0: 0.762938           # rad (43.71 deg), resting angle
    trigger_accel: 22.248      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t09.csv
    experiment: 3
    load: 1                    # kg
    trial: 9
    release_time: 2.385677     # s after frame 1
    release_frame: 479         # first frame at or after the release
    theta0: 0.755638           # rad (43.29 deg), resting angle
    trigger_accel: 15.803      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t10.csv
    experiment: 3
    load: 1                    # kg
    trial: 10
    release_time: 3.776177     # s after frame 1
    release_frame: 757         # first frame at or after the release
    theta0: 0.785775           # rad (45.02 deg), resting angle
    trigger_accel: 22.619      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_2kg_t11.csv
    experiment: 3
    load: 2                    # kg
    trial: 11
    release_time: 3.187216     # s after frame 1
    release_frame: 639         # first frame at or after the release
    theta0: 0.789152           # rad (45.22 deg), resting angle
    trigger_accel: 15.978      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_2kg_t12.csv
    experiment: 3
    load: 2                    # kg
    trial: 12
    release_time: 3.528120     # s after frame 1
    release_frame: 707         # first frame at or after the release
    theta0: 0.794512           # rad (45.52 deg), resting angle
    trigger_accel: 20.969      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_2kg_t13.csv
    experiment: 3
    load: 2                    # kg
    trial: 13
    release_time: 0.970625     # s after frame 1
    release_frame: 196         # first frame at or after the release
    theta0: 0.827496           # rad (47.41 deg), resting angle
    trigger_accel: 21.572      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t14.csv
    experiment: 3
    load: 0                    # kg
    trial: 14
    release_time: 3.606642     # s after frame 1
    release_frame: 723         # first frame at or after the release
    theta0: 0.791913           # rad (45.37 deg), resting angle
    trigger_accel: 15.538      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t15.csv
    experiment: 3
    load: 0                    # kg
    trial: 15
    release_time: 2.650091     # s after frame 1
    release_frame: 532         # first frame at or after the release
    theta0: 0.801716           # rad (45.93 deg), resting angle
    trigger_accel: 23.392      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t16.csv
    experiment: 3
    load: 0                    # kg
    trial: 16
    release_time: 3.216839     # s after frame 1
    release_frame: 645         # first frame at or after the release
    theta0: 0.787053           # rad (45.09 deg), resting angle
    trigger_accel: 17.369      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
