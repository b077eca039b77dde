# Manifest of a synthetic protocol written by armfit_synth: what each recording holds
# (release instant, resting angle, faults). Like the truth file it is the generator's
# hidden side: the fit must never read it.
synthetic: true
subject: P3
subject_file: "data/demo/quadratic_damping.yaml"
truth_file: "data/demo/truth/quadratic_damping.truth.yaml"
seed: 113
rate_hz: 200
frames: 2000        # per trial; frame k at (k - 1) / rate_hz
qc_window: 2      # s after the release: a gap here spoils the trial
format: angle      # t,theta files: 0.5 s of rest before the detected release, 2.5 s after
effects: [quadratic_damping]  # hidden, see the truth file
trials:
  - file: exp1_0kg_t01.csv
    experiment: 1
    load: 0                    # kg
    trial: 1
    release_time: 3.298354     # s after frame 1
    release_frame: 661         # first frame at or after the release
    theta0: 1.580335           # rad (90.55 deg), resting angle
    trigger_accel: 20.726      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t02.csv
    experiment: 1
    load: 0                    # kg
    trial: 2
    release_time: 2.438544     # s after frame 1
    release_frame: 489         # first frame at or after the release
    theta0: 1.571462           # rad (90.04 deg), resting angle
    trigger_accel: 18.070      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t03.csv
    experiment: 1
    load: 0                    # kg
    trial: 3
    release_time: 4.511094     # s after frame 1
    release_frame: 904         # first frame at or after the release
    theta0: 1.562708           # rad (89.54 deg), resting angle
    trigger_accel: 23.598      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t04.csv
    experiment: 1
    load: 0                    # kg
    trial: 4
    release_time: 2.597341     # s after frame 1
    release_frame: 521         # first frame at or after the release
    theta0: 1.562645           # rad (89.53 deg), resting angle
    trigger_accel: 15.633      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t05.csv
    experiment: 1
    load: 0                    # kg
    trial: 5
    release_time: 2.379772     # s after frame 1
    release_frame: 477         # first frame at or after the release
    theta0: 1.583960           # rad (90.75 deg), resting angle
    trigger_accel: 18.772      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t06.csv
    experiment: 1
    load: 1                    # kg
    trial: 6
    release_time: 0.587766     # s after frame 1
    release_frame: 119         # first frame at or after the release
    theta0: 1.548770           # rad (88.74 deg), resting angle
    trigger_accel: 16.795      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t07.csv
    experiment: 1
    load: 1                    # kg
    trial: 7
    release_time: 0.927594     # s after frame 1
    release_frame: 187         # first frame at or after the release
    theta0: 1.554013           # rad (89.04 deg), resting angle
    trigger_accel: 23.256      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t08.csv
    experiment: 1
    load: 1                    # kg
    trial: 8
    release_time: 4.545446     # s after frame 1
    release_frame: 911         # first frame at or after the release
    theta0: 1.572264           # rad (90.08 deg), resting angle
    trigger_accel: 20.005      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t09.csv
    experiment: 1
    load: 1                    # kg
    trial: 9
    release_time: 4.349044     # s after frame 1
    release_frame: 871         # first frame at or after the release
    theta0: 1.561789           # rad (89.48 deg), resting angle
    trigger_accel: 24.969      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t10.csv
    experiment: 1
    load: 1                    # kg
    trial: 10
    release_time: 0.770374     # s after frame 1
    release_frame: 156         # first frame at or after the release
    theta0: 1.532060           # rad (87.78 deg), resting angle
    trigger_accel: 19.622      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_2kg_t11.csv
    experiment: 1
    load: 2                    # kg
    trial: 11
    release_time: 3.764390     # s after frame 1
    release_frame: 754         # first frame at or after the release
    theta0: 1.609515           # rad (92.22 deg), resting angle
    trigger_accel: 21.897      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_2kg_t12.csv
    experiment: 1
    load: 2                    # kg
    trial: 12
    release_time: 4.693227     # s after frame 1
    release_frame: 940         # first frame at or after the release
    theta0: 1.555260           # rad (89.11 deg), resting angle
    trigger_accel: 15.941      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_2kg_t13.csv
    experiment: 1
    load: 2                    # kg
    trial: 13
    release_time: 3.113483     # s after frame 1
    release_frame: 624         # first frame at or after the release
    theta0: 1.543085           # rad (88.41 deg), resting angle
    trigger_accel: 17.870      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t14.csv
    experiment: 1
    load: 0                    # kg
    trial: 14
    release_time: 3.528214     # s after frame 1
    release_frame: 707         # first frame at or after the release
    theta0: 1.567757           # rad (89.83 deg), resting angle
    trigger_accel: 22.403      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t15.csv
    experiment: 1
    load: 0                    # kg
    trial: 15
    release_time: 0.798769     # s after frame 1
    release_frame: 161         # first frame at or after the release
    theta0: 1.565760           # rad (89.71 deg), resting angle
    trigger_accel: 20.376      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t16.csv
    experiment: 1
    load: 0                    # kg
    trial: 16
    release_time: 1.015301     # s after frame 1
    release_frame: 205         # first frame at or after the release
    theta0: 1.590704           # rad (91.14 deg), resting angle
    trigger_accel: 24.426      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t01.csv
    experiment: 2
    load: 0                    # kg
    trial: 1
    release_time: 2.916257     # s after frame 1
    release_frame: 585         # first frame at or after the release
    theta0: 2.607404           # rad (149.39 deg), resting angle
    trigger_accel: 21.621      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t02.csv
    experiment: 2
    load: 0                    # kg
    trial: 2
    release_time: 2.646309     # s after frame 1
    release_frame: 531         # first frame at or after the release
    theta0: 2.622099           # rad (150.24 deg), resting angle
    trigger_accel: 24.747      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t03.csv
    experiment: 2
    load: 0                    # kg
    trial: 3
    release_time: 3.109933     # s after frame 1
    release_frame: 623         # first frame at or after the release
    theta0: 2.603960           # rad (149.20 deg), resting angle
    trigger_accel: 19.905      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t04.csv
    experiment: 2
    load: 0                    # kg
    trial: 4
    release_time: 2.797654     # s after frame 1
    release_frame: 561         # first frame at or after the release
    theta0: 2.618956           # rad (150.06 deg), resting angle
    trigger_accel: 19.309      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t05.csv
    experiment: 2
    load: 0                    # kg
    trial: 5
    release_time: 2.652818     # s after frame 1
    release_frame: 532         # first frame at or after the release
    theta0: 2.620995           # rad (150.17 deg), resting angle
    trigger_accel: 21.308      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t06.csv
    experiment: 2
    load: 1                    # kg
    trial: 6
    release_time: 2.476962     # s after frame 1
    release_frame: 497         # first frame at or after the release
    theta0: 2.606915           # rad (149.37 deg), resting angle
    trigger_accel: 18.816      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t07.csv
    experiment: 2
    load: 1                    # kg
    trial: 7
    release_time: 0.992055     # s after frame 1
    release_frame: 200         # first frame at or after the release
    theta0: 2.622605           # rad (150.26 deg), resting angle
    trigger_accel: 18.623      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t08.csv
    experiment: 2
    load: 1                    # kg
    trial: 8
    release_time: 4.194967     # s after frame 1
    release_frame: 840         # first frame at or after the release
    theta0: 2.626209           # rad (150.47 deg), resting angle
    trigger_accel: 23.278      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t09.csv
    experiment: 2
    load: 1                    # kg
    trial: 9
    release_time: 3.794864     # s after frame 1
    release_frame: 760         # first frame at or after the release
    theta0: 2.606361           # rad (149.33 deg), resting angle
    trigger_accel: 16.552      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t10.csv
    experiment: 2
    load: 1                    # kg
    trial: 10
    release_time: 1.176030     # s after frame 1
    release_frame: 237         # first frame at or after the release
    theta0: 2.602744           # rad (149.13 deg), resting angle
    trigger_accel: 22.984      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_2kg_t11.csv
    experiment: 2
    load: 2                    # kg
    trial: 11
    release_time: 0.593372     # s after frame 1
    release_frame: 120         # first frame at or after the release
    theta0: 2.624407           # rad (150.37 deg), resting angle
    trigger_accel: 16.269      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_2kg_t12.csv
    experiment: 2
    load: 2                    # kg
    trial: 12
    release_time: 3.813364     # s after frame 1
    release_frame: 764         # first frame at or after the release
    theta0: 2.609548           # rad (149.52 deg), resting angle
    trigger_accel: 23.211      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_2kg_t13.csv
    experiment: 2
    load: 2                    # kg
    trial: 13
    release_time: 1.505149     # s after frame 1
    release_frame: 303         # first frame at or after the release
    theta0: 2.628513           # rad (150.60 deg), resting angle
    trigger_accel: 17.256      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t14.csv
    experiment: 2
    load: 0                    # kg
    trial: 14
    release_time: 4.705348     # s after frame 1
    release_frame: 943         # first frame at or after the release
    theta0: 2.657202           # rad (152.25 deg), resting angle
    trigger_accel: 18.291      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t15.csv
    experiment: 2
    load: 0                    # kg
    trial: 15
    release_time: 3.777728     # s after frame 1
    release_frame: 757         # first frame at or after the release
    theta0: 2.627470           # rad (150.54 deg), resting angle
    trigger_accel: 15.950      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t16.csv
    experiment: 2
    load: 0                    # kg
    trial: 16
    release_time: 2.238923     # s after frame 1
    release_frame: 449         # first frame at or after the release
    theta0: 2.616216           # rad (149.90 deg), resting angle
    trigger_accel: 16.756      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t01.csv
    experiment: 3
    load: 0                    # kg
    trial: 1
    release_time: 3.574629     # s after frame 1
    release_frame: 716         # first frame at or after the release
    theta0: 0.843144           # rad (48.31 deg), resting angle
    trigger_accel: 22.409      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t02.csv
    experiment: 3
    load: 0                    # kg
    trial: 2
    release_time: 1.544390     # s after frame 1
    release_frame: 310         # first frame at or after the release
    theta0: 0.820446           # rad (47.01 deg), resting angle
    trigger_accel: 21.407      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t03.csv
    experiment: 3
    load: 0                    # kg
    trial: 3
    release_time: 1.424544     # s after frame 1
    release_frame: 286         # first frame at or after the release
    theta0: 0.799638           # rad (45.82 deg), resting angle
    trigger_accel: 24.466      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t04.csv
    experiment: 3
    load: 0                    # kg
    trial: 4
    release_time: 1.751930     # s after frame 1
    release_frame: 352         # first frame at or after the release
    theta0: 0.793871           # rad (45.49 deg), resting angle
    trigger_accel: 17.996      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t05.csv
    experiment: 3
    load: 0                    # kg
    trial: 5
    release_time: 3.239989     # s after frame 1
    release_frame: 649         # first frame at or after the release
    theta0: 0.779257           # rad (44.65 deg), resting angle
    trigger_accel: 20.389      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t06.csv
    experiment: 3
    load: 1                    # kg
    trial: 6
    release_time: 3.230631     # s after frame 1
    release_frame: 648         # first frame at or after the release
    theta0: 0.790580           # rad (45.30 deg), resting angle
    trigger_accel: 17.470      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t07.csv
    experiment: 3
    load: 1                    # kg
    trial: 7
    release_time: 3.503581     # s after frame 1
    release_frame: 702         # first frame at or after the release
    theta0: 0.794663           # rad (45.53 deg), resting angle
    trigger_accel: 23.834      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t08.csv
    experiment: 3
    load: 1                    # kg
    trial: 8
    release_time: 1.395970     # s after frame 1
    release_frame: 281         # first frame at or after the release
    theta0: 0.719085           # rad (41.20 deg), resting angle
    trigger_accel: 15.783      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t09.csv
    experiment: 3
    load: 1                    # kg
    trial: 9
    release_time: 3.553156     # s after frame 1
    release_frame: 712         # first frame at or after the release
    theta0: 0.791326           # rad (45.34 deg), resting angle
    trigger_accel: 21.317      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t10.csv
    experiment: 3
    load: 1                    # kg
    trial: 10
    release_time: 4.346313     # s after frame 1
    release_frame: 871         # first frame at or after the release
    theta0: 0.774102           # rad (44.35 deg), resting angle
    trigger_accel: 21.642      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_2kg_t11.csv
    experiment: 3
    load: 2                    # kg
    trial: 11
    release_time: 1.982097     # s after frame 1
    release_frame: 398         # first frame at or after the release
    theta0: 0.775878           # rad (44.45 deg), resting angle
    trigger_accel: 18.217      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_2kg_t12.csv
    experiment: 3
    load: 2                    # kg
    trial: 12
    release_time: 0.603237     # s after frame 1
    release_frame: 122         # first frame at or after the release
    theta0: 0.783055           # rad (44.87 deg), resting angle
    trigger_accel: 17.713      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_2kg_t13.csv
    experiment: 3
    load: 2                    # kg
    trial: 13
    release_time: 3.074052     # s after frame 1
    release_frame: 616         # first frame at or after the release
    theta0: 0.763386           # rad (43.74 deg), resting angle
    trigger_accel: 16.734      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t14.csv
    experiment: 3
    load: 0                    # kg
    trial: 14
    release_time: 3.424996     # s after frame 1
    release_frame: 686         # first frame at or after the release
    theta0: 0.805177           # rad (46.13 deg), resting angle
    trigger_accel: 15.693      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t15.csv
    experiment: 3
    load: 0                    # kg
    trial: 15
    release_time: 3.345540     # s after frame 1
    release_frame: 671         # first frame at or after the release
    theta0: 0.773517           # rad (44.32 deg), resting angle
    trigger_accel: 19.840      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t16.csv
    experiment: 3
    load: 0                    # kg
    trial: 16
    release_time: 3.286155     # s after frame 1
    release_frame: 659         # first frame at or after the release
    theta0: 0.769068           # rad (44.06 deg), resting angle
    trigger_accel: 16.976      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
