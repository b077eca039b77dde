# Manifest of a synthetic protocol written by armfit_synth: what each recording holds
# (release instant, resting angle, faults). Like the truth file it is the generator's
# hidden side: the fit must never read it.
synthetic: true
subject: P3
subject_file: "data/demo/muscle_passive_nonlinear.yaml"
truth_file: "data/demo/truth/muscle_passive_nonlinear.truth.yaml"
seed: 108
rate_hz: 200
frames: 2000        # per trial; frame k at (k - 1) / rate_hz
qc_window: 2      # s after the release: a gap here spoils the trial
format: angle      # t,theta files: 0.5 s of rest before the detected release, 2.5 s after
effects: [muscle_passive_nonlinear]  # hidden, see the truth file
trials:
  - file: exp1_0kg_t01.csv
    experiment: 1
    load: 0                    # kg
    trial: 1
    release_time: 1.981244     # s after frame 1
    release_frame: 398         # first frame at or after the release
    theta0: 1.587961           # rad (90.98 deg), resting angle
    trigger_accel: 21.964      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t02.csv
    experiment: 1
    load: 0                    # kg
    trial: 2
    release_time: 3.709351     # s after frame 1
    release_frame: 743         # first frame at or after the release
    theta0: 1.580978           # rad (90.58 deg), resting angle
    trigger_accel: 19.030      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t03.csv
    experiment: 1
    load: 0                    # kg
    trial: 3
    release_time: 3.957343     # s after frame 1
    release_frame: 793         # first frame at or after the release
    theta0: 1.552518           # rad (88.95 deg), resting angle
    trigger_accel: 18.494      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t04.csv
    experiment: 1
    load: 0                    # kg
    trial: 4
    release_time: 4.227474     # s after frame 1
    release_frame: 847         # first frame at or after the release
    theta0: 1.576476           # rad (90.33 deg), resting angle
    trigger_accel: 23.934      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t05.csv
    experiment: 1
    load: 0                    # kg
    trial: 5
    release_time: 4.034352     # s after frame 1
    release_frame: 808         # first frame at or after the release
    theta0: 1.566009           # rad (89.73 deg), resting angle
    trigger_accel: 15.221      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t06.csv
    experiment: 1
    load: 1                    # kg
    trial: 6
    release_time: 0.662604     # s after frame 1
    release_frame: 134         # first frame at or after the release
    theta0: 1.577005           # rad (90.36 deg), resting angle
    trigger_accel: 19.415      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t07.csv
    experiment: 1
    load: 1                    # kg
    trial: 7
    release_time: 2.199220     # s after frame 1
    release_frame: 441         # first frame at or after the release
    theta0: 1.581115           # rad (90.59 deg), resting angle
    trigger_accel: 24.038      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t08.csv
    experiment: 1
    load: 1                    # kg
    trial: 8
    release_time: 3.859283     # s after frame 1
    release_frame: 773         # first frame at or after the release
    theta0: 1.570345           # rad (89.97 deg), resting angle
    trigger_accel: 23.264      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t09.csv
    experiment: 1
    load: 1                    # kg
    trial: 9
    release_time: 0.771487     # s after frame 1
    release_frame: 156         # first frame at or after the release
    theta0: 1.561821           # rad (89.49 deg), resting angle
    trigger_accel: 15.477      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t10.csv
    experiment: 1
    load: 1                    # kg
    trial: 10
    release_time: 1.349936     # s after frame 1
    release_frame: 271         # first frame at or after the release
    theta0: 1.585201           # rad (90.83 deg), resting angle
    trigger_accel: 22.730      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_2kg_t11.csv
    experiment: 1
    load: 2                    # kg
    trial: 11
    release_time: 3.461073     # s after frame 1
    release_frame: 694         # first frame at or after the release
    theta0: 1.541237           # rad (88.31 deg), resting angle
    trigger_accel: 19.453      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_2kg_t12.csv
    experiment: 1
    load: 2                    # kg
    trial: 12
    release_time: 1.613106     # s after frame 1
    release_frame: 324         # first frame at or after the release
    theta0: 1.588057           # rad (90.99 deg), resting angle
    trigger_accel: 19.242      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_2kg_t13.csv
    experiment: 1
    load: 2                    # kg
    trial: 13
    release_time: 3.730611     # s after frame 1
    release_frame: 748         # first frame at or after the release
    theta0: 1.541916           # rad (88.35 deg), resting angle
    trigger_accel: 16.413      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t14.csv
    experiment: 1
    load: 0                    # kg
    trial: 14
    release_time: 3.279599     # s after frame 1
    release_frame: 657         # first frame at or after the release
    theta0: 1.559138           # rad (89.33 deg), resting angle
    trigger_accel: 21.836      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t15.csv
    experiment: 1
    load: 0                    # kg
    trial: 15
    release_time: 0.761616     # s after frame 1
    release_frame: 154         # first frame at or after the release
    theta0: 1.541108           # rad (88.30 deg), resting angle
    trigger_accel: 22.679      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t16.csv
    experiment: 1
    load: 0                    # kg
    trial: 16
    release_time: 4.926640     # s after frame 1
    release_frame: 987         # first frame at or after the release
    theta0: 1.561260           # rad (89.45 deg), resting angle
    trigger_accel: 16.443      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t01.csv
    experiment: 2
    load: 0                    # kg
    trial: 1
    release_time: 0.658026     # s after frame 1
    release_frame: 133         # first frame at or after the release
    theta0: 2.609510           # rad (149.51 deg), resting angle
    trigger_accel: 17.063      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t02.csv
    experiment: 2
    load: 0                    # kg
    trial: 2
    release_time: 2.926673     # s after frame 1
    release_frame: 587         # first frame at or after the release
    theta0: 2.610201           # rad (149.55 deg), resting angle
    trigger_accel: 18.444      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t03.csv
    experiment: 2
    load: 0                    # kg
    trial: 3
    release_time: 2.919415     # s after frame 1
    release_frame: 585         # first frame at or after the release
    theta0: 2.618754           # rad (150.04 deg), resting angle
    trigger_accel: 16.126      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t04.csv
    experiment: 2
    load: 0                    # kg
    trial: 4
    release_time: 4.758643     # s after frame 1
    release_frame: 953         # first frame at or after the release
    theta0: 2.625892           # rad (150.45 deg), resting angle
    trigger_accel: 16.095      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t05.csv
    experiment: 2
    load: 0                    # kg
    trial: 5
    release_time: 3.520430     # s after frame 1
    release_frame: 706         # first frame at or after the release
    theta0: 2.589857           # rad (148.39 deg), resting angle
    trigger_accel: 19.241      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t06.csv
    experiment: 2
    load: 1                    # kg
    trial: 6
    release_time: 2.544287     # s after frame 1
    release_frame: 510         # first frame at or after the release
    theta0: 2.613860           # rad (149.76 deg), resting angle
    trigger_accel: 23.237      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t07.csv
    experiment: 2
    load: 1                    # kg
    trial: 7
    release_time: 3.444104     # s after frame 1
    release_frame: 690         # first frame at or after the release
    theta0: 2.617892           # rad (149.99 deg), resting angle
    trigger_accel: 20.961      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t08.csv
    experiment: 2
    load: 1                    # kg
    trial: 8
    release_time: 4.645668     # s after frame 1
    release_frame: 931         # first frame at or after the release
    theta0: 2.614327           # rad (149.79 deg), resting angle
    trigger_accel: 24.803      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t09.csv
    experiment: 2
    load: 1                    # kg
    trial: 9
    release_time: 2.202922     # s after frame 1
    release_frame: 442         # first frame at or after the release
    theta0: 2.633464           # rad (150.89 deg), resting angle
    trigger_accel: 22.563      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t10.csv
    experiment: 2
    load: 1                    # kg
    trial: 10
    release_time: 3.095609     # s after frame 1
    release_frame: 621         # first frame at or after the release
    theta0: 2.608573           # rad (149.46 deg), resting angle
    trigger_accel: 23.930      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_2kg_t11.csv
    experiment: 2
    load: 2                    # kg
    trial: 11
    release_time: 2.498451     # s after frame 1
    release_frame: 501         # first frame at or after the release
    theta0: 2.607911           # rad (149.42 deg), resting angle
    trigger_accel: 19.288      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_2kg_t12.csv
    experiment: 2
    load: 2                    # kg
    trial: 12
    release_time: 2.575987     # s after frame 1
    release_frame: 517         # first frame at or after the release
    theta0: 2.600259           # rad (148.98 deg), resting angle
    trigger_accel: 21.179      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_2kg_t13.csv
    experiment: 2
    load: 2                    # kg
    trial: 13
    release_time: 1.875076     # s after frame 1
    release_frame: 377         # first frame at or after the release
    theta0: 2.621694           # rad (150.21 deg), resting angle
    trigger_accel: 19.058      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t14.csv
    experiment: 2
    load: 0                    # kg
    trial: 14
    release_time: 0.651149     # s after frame 1
    release_frame: 132         # first frame at or after the release
    theta0: 2.605438           # rad (149.28 deg), resting angle
    trigger_accel: 23.036      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t15.csv
    experiment: 2
    load: 0                    # kg
    trial: 15
    release_time: 0.775283     # s after frame 1
    release_frame: 157         # first frame at or after the release
    theta0: 2.602685           # rad (149.12 deg), resting angle
    trigger_accel: 21.124      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t16.csv
    experiment: 2
    load: 0                    # kg
    trial: 16
    release_time: 2.986094     # s after frame 1
    release_frame: 599         # first frame at or after the release
    theta0: 2.610887           # rad (149.59 deg), resting angle
    trigger_accel: 20.221      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t01.csv
    experiment: 3
    load: 0                    # kg
    trial: 1
    release_time: 4.827873     # s after frame 1
    release_frame: 967         # first frame at or after the release
    theta0: 0.774902           # rad (44.40 deg), resting angle
    trigger_accel: 15.848      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t02.csv
    experiment: 3
    load: 0                    # kg
    trial: 2
    release_time: 3.040318     # s after frame 1
    release_frame: 610         # first frame at or after the release
    theta0: 0.783603           # rad (44.90 deg), resting angle
    trigger_accel: 23.220      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t03.csv
    experiment: 3
    load: 0                    # kg
    trial: 3
    release_time: 1.898127     # s after frame 1
    release_frame: 381         # first frame at or after the release
    theta0: 0.772507           # rad (44.26 deg), resting angle
    trigger_accel: 22.185      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t04.csv
    experiment: 3
    load: 0                    # kg
    trial: 4
    release_time: 4.047819     # s after frame 1
    release_frame: 811         # first frame at or after the release
    theta0: 0.739796           # rad (42.39 deg), resting angle
    trigger_accel: 23.101      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t05.csv
    experiment: 3
    load: 0                    # kg
    trial: 5
    release_time: 1.752023     # s after frame 1
    release_frame: 352         # first frame at or after the release
    theta0: 0.783220           # rad (44.88 deg), resting angle
    trigger_accel: 16.430      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t06.csv
    experiment: 3
    load: 1                    # kg
    trial: 6
    release_time: 4.687109     # s after frame 1
    release_frame: 939         # first frame at or after the release
    theta0: 0.767965           # rad (44.00 deg), resting angle
    trigger_accel: 21.474      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t07.csv
    experiment: 3
    load: 1                    # kg
    trial: 7
    release_time: 2.441787     # s after frame 1
    release_frame: 490         # first frame at or after the release
    theta0: 0.807082           # rad (46.24 deg), resting angle
    trigger_accel: 23.952      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t08.csv
    experiment: 3
    load: 1                    # kg
    trial: 8
    release_time: 2.949852     # s after frame 1
    release_frame: 591         # first frame at or after the release
    theta0: 0.794376           # rad (45.51 deg), resting angle
    trigger_accel: 16.829      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t09.csv
    experiment: 3
    load: 1                    # kg
    trial: 9
    release_time: 4.109519     # s after frame 1
    release_frame: 823         # first frame at or after the release
    theta0: 0.767410           # rad (43.97 deg), resting angle
    trigger_accel: 23.805      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t10.csv
    experiment: 3
    load: 1                    # kg
    trial: 10
    release_time: 2.167867     # s after frame 1
    release_frame: 435         # first frame at or after the release
    theta0: 0.792071           # rad (45.38 deg), resting angle
    trigger_accel: 21.322      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_2kg_t11.csv
    experiment: 3
    load: 2                    # kg
    trial: 11
    release_time: 0.969090     # s after frame 1
    release_frame: 195         # first frame at or after the release
    theta0: 0.786161           # rad (45.04 deg), resting angle
    trigger_accel: 21.001      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_2kg_t12.csv
    experiment: 3
    load: 2                    # kg
    trial: 12
    release_time: 4.872928     # s after frame 1
    release_frame: 976         # first frame at or after the release
    theta0: 0.788524           # rad (45.18 deg), resting angle
    trigger_accel: 24.743      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_2kg_t13.csv
    experiment: 3
    load: 2                    # kg
    trial: 13
    release_time: 1.184306     # s after frame 1
    release_frame: 238         # first frame at or after the release
    theta0: 0.795401           # rad (45.57 deg), resting angle
    trigger_accel: 24.581      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t14.csv
    experiment: 3
    load: 0                    # kg
    trial: 14
    release_time: 1.564762     # s after frame 1
    release_frame: 314         # first frame at or after the release
    theta0: 0.797106           # rad (45.67 deg), resting angle
    trigger_accel: 17.327      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t15.csv
    experiment: 3
    load: 0                    # kg
    trial: 15
    release_time: 4.576010     # s after frame 1
    release_frame: 917         # first frame at or after the release
    theta0: 0.774215           # rad (44.36 deg), resting angle
    trigger_accel: 21.777      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t16.csv
    experiment: 3
    load: 0                    # kg
    trial: 16
    release_time: 4.178383     # s after frame 1
    release_frame: 837         # first frame at or after the release
    theta0: 0.803410           # rad (46.03 deg), resting angle
    trigger_accel: 15.361      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
