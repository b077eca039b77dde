# Manifest of a synthetic protocol written by armfit_synth: what each recording holds
# (release instant, resting angle, faults). Like the truth file it is the generator's
# hidden side: the fit must never read it.
synthetic: true
subject: P2
subject_file: "data/demo/inertia_error.yaml"
truth_file: "data/demo/truth/inertia_error.truth.yaml"
seed: 110
rate_hz: 200
frames: 2000        # per trial; frame k at (k - 1) / rate_hz
qc_window: 2      # s after the release: a gap here spoils the trial
format: angle      # t,theta files: 0.5 s of rest before the detected release, 2.5 s after
effects: [inertia_error]  # hidden, see the truth file
trials:
  - file: exp1_0kg_t01.csv
    experiment: 1
    load: 0                    # kg
    trial: 1
    release_time: 1.974152     # s after frame 1
    release_frame: 396         # first frame at or after the release
    theta0: 1.552821           # rad (88.97 deg), resting angle
    trigger_accel: 22.949      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t02.csv
    experiment: 1
    load: 0                    # kg
    trial: 2
    release_time: 1.763366     # s after frame 1
    release_frame: 354         # first frame at or after the release
    theta0: 1.597132           # rad (91.51 deg), resting angle
    trigger_accel: 23.330      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t03.csv
    experiment: 1
    load: 0                    # kg
    trial: 3
    release_time: 3.788907     # s after frame 1
    release_frame: 759         # first frame at or after the release
    theta0: 1.542529           # rad (88.38 deg), resting angle
    trigger_accel: 22.756      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t04.csv
    experiment: 1
    load: 0                    # kg
    trial: 4
    release_time: 3.772886     # s after frame 1
    release_frame: 756         # first frame at or after the release
    theta0: 1.574115           # rad (90.19 deg), resting angle
    trigger_accel: 19.402      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t05.csv
    experiment: 1
    load: 0                    # kg
    trial: 5
    release_time: 4.704112     # s after frame 1
    release_frame: 942         # first frame at or after the release
    theta0: 1.552916           # rad (88.98 deg), resting angle
    trigger_accel: 20.546      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t06.csv
    experiment: 1
    load: 1                    # kg
    trial: 6
    release_time: 1.460218     # s after frame 1
    release_frame: 294         # first frame at or after the release
    theta0: 1.579367           # rad (90.49 deg), resting angle
    trigger_accel: 19.799      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t07.csv
    experiment: 1
    load: 1                    # kg
    trial: 7
    release_time: 4.961845     # s after frame 1
    release_frame: 994         # first frame at or after the release
    theta0: 1.554024           # rad (89.04 deg), resting angle
    trigger_accel: 23.877      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t08.csv
    experiment: 1
    load: 1                    # kg
    trial: 8
    release_time: 1.353485     # s after frame 1
    release_frame: 272         # first frame at or after the release
    theta0: 1.585868           # rad (90.86 deg), resting angle
    trigger_accel: 23.193      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t09.csv
    experiment: 1
    load: 1                    # kg
    trial: 9
    release_time: 1.177169     # s after frame 1
    release_frame: 237         # first frame at or after the release
    theta0: 1.589666           # rad (91.08 deg), resting angle
    trigger_accel: 24.988      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t10.csv
    experiment: 1
    load: 1                    # kg
    trial: 10
    release_time: 1.813556     # s after frame 1
    release_frame: 364         # first frame at or after the release
    theta0: 1.564957           # rad (89.67 deg), resting angle
    trigger_accel: 24.776      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_2kg_t11.csv
    experiment: 1
    load: 2                    # kg
    trial: 11
    release_time: 0.520266     # s after frame 1
    release_frame: 106         # first frame at or after the release
    theta0: 1.571855           # rad (90.06 deg), resting angle
    trigger_accel: 16.996      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_2kg_t12.csv
    experiment: 1
    load: 2                    # kg
    trial: 12
    release_time: 1.923428     # s after frame 1
    release_frame: 386         # first frame at or after the release
    theta0: 1.560231           # rad (89.39 deg), resting angle
    trigger_accel: 17.287      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_2kg_t13.csv
    experiment: 1
    load: 2                    # kg
    trial: 13
    release_time: 3.392484     # s after frame 1
    release_frame: 680         # first frame at or after the release
    theta0: 1.538948           # rad (88.18 deg), resting angle
    trigger_accel: 18.883      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t14.csv
    experiment: 1
    load: 0                    # kg
    trial: 14
    release_time: 2.752816     # s after frame 1
    release_frame: 552         # first frame at or after the release
    theta0: 1.544004           # rad (88.46 deg), resting angle
    trigger_accel: 16.644      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t15.csv
    experiment: 1
    load: 0                    # kg
    trial: 15
    release_time: 2.505621     # s after frame 1
    release_frame: 503         # first frame at or after the release
    theta0: 1.560124           # rad (89.39 deg), resting angle
    trigger_accel: 20.542      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t16.csv
    experiment: 1
    load: 0                    # kg
    trial: 16
    release_time: 2.949768     # s after frame 1
    release_frame: 591         # first frame at or after the release
    theta0: 1.609147           # rad (92.20 deg), resting angle
    trigger_accel: 15.777      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t01.csv
    experiment: 2
    load: 0                    # kg
    trial: 1
    release_time: 4.112591     # s after frame 1
    release_frame: 824         # first frame at or after the release
    theta0: 2.616390           # rad (149.91 deg), resting angle
    trigger_accel: 23.126      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t02.csv
    experiment: 2
    load: 0                    # kg
    trial: 2
    release_time: 2.381123     # s after frame 1
    release_frame: 478         # first frame at or after the release
    theta0: 2.610034           # rad (149.54 deg), resting angle
    trigger_accel: 24.700      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t03.csv
    experiment: 2
    load: 0                    # kg
    trial: 3
    release_time: 1.628048     # s after frame 1
    release_frame: 327         # first frame at or after the release
    theta0: 2.652882           # rad (152.00 deg), resting angle
    trigger_accel: 15.846      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t04.csv
    experiment: 2
    load: 0                    # kg
    trial: 4
    release_time: 2.510219     # s after frame 1
    release_frame: 504         # first frame at or after the release
    theta0: 2.614617           # rad (149.81 deg), resting angle
    trigger_accel: 20.527      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t05.csv
    experiment: 2
    load: 0                    # kg
    trial: 5
    release_time: 4.646300     # s after frame 1
    release_frame: 931         # first frame at or after the release
    theta0: 2.607956           # rad (149.42 deg), resting angle
    trigger_accel: 18.082      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t06.csv
    experiment: 2
    load: 1                    # kg
    trial: 6
    release_time: 4.676435     # s after frame 1
    release_frame: 937         # first frame at or after the release
    theta0: 2.617759           # rad (149.99 deg), resting angle
    trigger_accel: 21.637      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t07.csv
    experiment: 2
    load: 1                    # kg
    trial: 7
    release_time: 3.681723     # s after frame 1
    release_frame: 738         # first frame at or after the release
    theta0: 2.619060           # rad (150.06 deg), resting angle
    trigger_accel: 21.403      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t08.csv
    experiment: 2
    load: 1                    # kg
    trial: 8
    release_time: 3.681963     # s after frame 1
    release_frame: 738         # first frame at or after the release
    theta0: 2.639783           # rad (151.25 deg), resting angle
    trigger_accel: 17.374      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t09.csv
    experiment: 2
    load: 1                    # kg
    trial: 9
    release_time: 1.591892     # s after frame 1
    release_frame: 320         # first frame at or after the release
    theta0: 2.568759           # rad (147.18 deg), resting angle
    trigger_accel: 16.389      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t10.csv
    experiment: 2
    load: 1                    # kg
    trial: 10
    release_time: 3.675785     # s after frame 1
    release_frame: 737         # first frame at or after the release
    theta0: 2.647285           # rad (151.68 deg), resting angle
    trigger_accel: 16.163      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_2kg_t11.csv
    experiment: 2
    load: 2                    # kg
    trial: 11
    release_time: 3.733194     # s after frame 1
    release_frame: 748         # first frame at or after the release
    theta0: 2.615537           # rad (149.86 deg), resting angle
    trigger_accel: 15.077      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_2kg_t12.csv
    experiment: 2
    load: 2                    # kg
    trial: 12
    release_time: 2.593763     # s after frame 1
    release_frame: 520         # first frame at or after the release
    theta0: 2.599028           # rad (148.91 deg), resting angle
    trigger_accel: 18.761      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_2kg_t13.csv
    experiment: 2
    load: 2                    # kg
    trial: 13
    release_time: 4.093488     # s after frame 1
    release_frame: 820         # first frame at or after the release
    theta0: 2.625238           # rad (150.42 deg), resting angle
    trigger_accel: 22.031      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t14.csv
    experiment: 2
    load: 0                    # kg
    trial: 14
    release_time: 3.145615     # s after frame 1
    release_frame: 631         # first frame at or after the release
    theta0: 2.617677           # rad (149.98 deg), resting angle
    trigger_accel: 15.144      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t15.csv
    experiment: 2
    load: 0                    # kg
    trial: 15
    release_time: 1.560601     # s after frame 1
    release_frame: 314         # first frame at or after the release
    theta0: 2.609639           # rad (149.52 deg), resting angle
    trigger_accel: 16.728      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t16.csv
    experiment: 2
    load: 0                    # kg
    trial: 16
    release_time: 3.152407     # s after frame 1
    release_frame: 632         # first frame at or after the release
    theta0: 2.651114           # rad (151.90 deg), resting angle
    trigger_accel: 20.358      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t01.csv
    experiment: 3
    load: 0                    # kg
    trial: 1
    release_time: 2.859678     # s after frame 1
    release_frame: 573         # first frame at or after the release
    theta0: 0.792201           # rad (45.39 deg), resting angle
    trigger_accel: 23.668      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t02.csv
    experiment: 3
    load: 0                    # kg
    trial: 2
    release_time: 3.698715     # s after frame 1
    release_frame: 741         # first frame at or after the release
    theta0: 0.766331           # rad (43.91 deg), resting angle
    trigger_accel: 15.017      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t03.csv
    experiment: 3
    load: 0                    # kg
    trial: 3
    release_time: 3.831269     # s after frame 1
    release_frame: 768         # first frame at or after the release
    theta0: 0.761080           # rad (43.61 deg), resting angle
    trigger_accel: 21.848      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t04.csv
    experiment: 3
    load: 0                    # kg
    trial: 4
    release_time: 4.105107     # s after frame 1
    release_frame: 823         # first frame at or after the release
    theta0: 0.784782           # rad (44.96 deg), resting angle
    trigger_accel: 16.151      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t05.csv
    experiment: 3
    load: 0                    # kg
    trial: 5
    release_time: 2.446998     # s after frame 1
    release_frame: 491         # first frame at or after the release
    theta0: 0.802808           # rad (46.00 deg), resting angle
    trigger_accel: 16.751      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t06.csv
    experiment: 3
    load: 1                    # kg
    trial: 6
    release_time: 0.803070     # s after frame 1
    release_frame: 162         # first frame at or after the release
    theta0: 0.774698           # rad (44.39 deg), resting angle
    trigger_accel: 18.048      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t07.csv
    experiment: 3
    load: 1                    # kg
    trial: 7
    release_time: 3.468464     # s after frame 1
    release_frame: 695         # first frame at or after the release
    theta0: 0.815425           # rad (46.72 deg), resting angle
    trigger_accel: 23.849      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t08.csv
    experiment: 3
    load: 1                    # kg
    trial: 8
    release_time: 3.655581     # s after frame 1
    release_frame: 733         # first frame at or after the release
    theta0: 0.774816           # rad (44.39 deg), resting angle
    trigger_accel: 24.170      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t09.csv
    experiment: 3
    load: 1                    # kg
    trial: 9
    release_time: 2.041014     # s after frame 1
    release_frame: 410         # first frame at or after the release
    theta0: 0.806830           # rad (46.23 deg), resting angle
    trigger_accel: 21.576      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t10.csv
    experiment: 3
    load: 1                    # kg
    trial: 10
    release_time: 4.942304     # s after frame 1
    release_frame: 990         # first frame at or after the release
    theta0: 0.757420           # rad (43.40 deg), resting angle
    trigger_accel: 17.997      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_2kg_t11.csv
    experiment: 3
    load: 2                    # kg
    trial: 11
    release_time: 1.562162     # s after frame 1
    release_frame: 314         # first frame at or after the release
    theta0: 0.777615           # rad (44.55 deg), resting angle
    trigger_accel: 20.091      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_2kg_t12.csv
    experiment: 3
    load: 2                    # kg
    trial: 12
    release_time: 3.840656     # s after frame 1
    release_frame: 770         # first frame at or after the release
    theta0: 0.779156           # rad (44.64 deg), resting angle
    trigger_accel: 23.765      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_2kg_t13.csv
    experiment: 3
    load: 2                    # kg
    trial: 13
    release_time: 4.772608     # s after frame 1
    release_frame: 956         # first frame at or after the release
    theta0: 0.776690           # rad (44.50 deg), resting angle
    trigger_accel: 15.968      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t14.csv
    experiment: 3
    load: 0                    # kg
    trial: 14
    release_time: 2.829060     # s after frame 1
    release_frame: 567         # first frame at or after the release
    theta0: 0.782625           # rad (44.84 deg), resting angle
    trigger_accel: 17.540      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t15.csv
    experiment: 3
    load: 0                    # kg
    trial: 15
    release_time: 3.910812     # s after frame 1
    release_frame: 784         # first frame at or after the release
    theta0: 0.760312           # rad (43.56 deg), resting angle
    trigger_accel: 24.235      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t16.csv
    experiment: 3
    load: 0                    # kg
    trial: 16
    release_time: 3.472295     # s after frame 1
    release_frame: 696         # first frame at or after the release
    theta0: 0.781047           # rad (44.75 deg), resting angle
    trigger_accel: 18.697      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
