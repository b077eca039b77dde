# Manifest of a synthetic protocol written by armfit_synth: what each recording holds
# (release instant, resting angle, faults). Like the truth file it is the generator's
# hidden side: the fit must never read it.
synthetic: true
subject: P2
subject_file: "data/demo/thixotropy.yaml"
truth_file: "data/demo/truth/thixotropy.truth.yaml"
seed: 115
rate_hz: 200
frames: 2000        # per trial; frame k at (k - 1) / rate_hz
qc_window: 2      # s after the release: a gap here spoils the trial
format: angle      # t,theta files: 0.5 s of rest before the detected release, 2.5 s after
effects: [thixotropy]  # hidden, see the truth file
trials:
  - file: exp1_0kg_t01.csv
    experiment: 1
    load: 0                    # kg
    trial: 1
    release_time: 2.948668     # s after frame 1
    release_frame: 591         # first frame at or after the release
    theta0: 1.560960           # rad (89.44 deg), resting angle
    trigger_accel: 15.711      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t02.csv
    experiment: 1
    load: 0                    # kg
    trial: 2
    release_time: 0.965910     # s after frame 1
    release_frame: 195         # first frame at or after the release
    theta0: 1.581869           # rad (90.63 deg), resting angle
    trigger_accel: 16.221      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t03.csv
    experiment: 1
    load: 0                    # kg
    trial: 3
    release_time: 3.457162     # s after frame 1
    release_frame: 693         # first frame at or after the release
    theta0: 1.576808           # rad (90.34 deg), resting angle
    trigger_accel: 24.782      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t04.csv
    experiment: 1
    load: 0                    # kg
    trial: 4
    release_time: 3.029999     # s after frame 1
    release_frame: 607         # first frame at or after the release
    theta0: 1.562333           # rad (89.52 deg), resting angle
    trigger_accel: 16.101      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t05.csv
    experiment: 1
    load: 0                    # kg
    trial: 5
    release_time: 4.503298     # s after frame 1
    release_frame: 902         # first frame at or after the release
    theta0: 1.571068           # rad (90.02 deg), resting angle
    trigger_accel: 21.616      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t06.csv
    experiment: 1
    load: 1                    # kg
    trial: 6
    release_time: 3.113484     # s after frame 1
    release_frame: 624         # first frame at or after the release
    theta0: 1.603340           # rad (91.86 deg), resting angle
    trigger_accel: 23.978      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t07.csv
    experiment: 1
    load: 1                    # kg
    trial: 7
    release_time: 2.329890     # s after frame 1
    release_frame: 467         # first frame at or after the release
    theta0: 1.578173           # rad (90.42 deg), resting angle
    trigger_accel: 19.200      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t08.csv
    experiment: 1
    load: 1                    # kg
    trial: 8
    release_time: 0.596022     # s after frame 1
    release_frame: 121         # first frame at or after the release
    theta0: 1.611328           # rad (92.32 deg), resting angle
    trigger_accel: 21.234      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t09.csv
    experiment: 1
    load: 1                    # kg
    trial: 9
    release_time: 4.025024     # s after frame 1
    release_frame: 807         # first frame at or after the release
    theta0: 1.565495           # rad (89.70 deg), resting angle
    trigger_accel: 19.776      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t10.csv
    experiment: 1
    load: 1                    # kg
    trial: 10
    release_time: 3.225618     # s after frame 1
    release_frame: 647         # first frame at or after the release
    theta0: 1.570798           # rad (90.00 deg), resting angle
    trigger_accel: 20.007      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_2kg_t11.csv
    experiment: 1
    load: 2                    # kg
    trial: 11
    release_time: 1.702845     # s after frame 1
    release_frame: 342         # first frame at or after the release
    theta0: 1.592404           # rad (91.24 deg), resting angle
    trigger_accel: 15.552      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_2kg_t12.csv
    experiment: 1
    load: 2                    # kg
    trial: 12
    release_time: 4.234265     # s after frame 1
    release_frame: 848         # first frame at or after the release
    theta0: 1.576887           # rad (90.35 deg), resting angle
    trigger_accel: 22.118      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_2kg_t13.csv
    experiment: 1
    load: 2                    # kg
    trial: 13
    release_time: 4.463280     # s after frame 1
    release_frame: 894         # first frame at or after the release
    theta0: 1.551305           # rad (88.88 deg), resting angle
    trigger_accel: 20.580      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t14.csv
    experiment: 1
    load: 0                    # kg
    trial: 14
    release_time: 2.522119     # s after frame 1
    release_frame: 506         # first frame at or after the release
    theta0: 1.557729           # rad (89.25 deg), resting angle
    trigger_accel: 21.421      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t15.csv
    experiment: 1
    load: 0                    # kg
    trial: 15
    release_time: 4.372055     # s after frame 1
    release_frame: 876         # first frame at or after the release
    theta0: 1.554877           # rad (89.09 deg), resting angle
    trigger_accel: 24.289      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t16.csv
    experiment: 1
    load: 0                    # kg
    trial: 16
    release_time: 2.018773     # s after frame 1
    release_frame: 405         # first frame at or after the release
    theta0: 1.556559           # rad (89.18 deg), resting angle
    trigger_accel: 17.316      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t01.csv
    experiment: 2
    load: 0                    # kg
    trial: 1
    release_time: 2.091233     # s after frame 1
    release_frame: 420         # first frame at or after the release
    theta0: 2.588377           # rad (148.30 deg), resting angle
    trigger_accel: 20.127      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t02.csv
    experiment: 2
    load: 0                    # kg
    trial: 2
    release_time: 2.062779     # s after frame 1
    release_frame: 414         # first frame at or after the release
    theta0: 2.625073           # rad (150.41 deg), resting angle
    trigger_accel: 16.489      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t03.csv
    experiment: 2
    load: 0                    # kg
    trial: 3
    release_time: 0.922079     # s after frame 1
    release_frame: 186         # first frame at or after the release
    theta0: 2.637798           # rad (151.13 deg), resting angle
    trigger_accel: 20.514      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t04.csv
    experiment: 2
    load: 0                    # kg
    trial: 4
    release_time: 4.113616     # s after frame 1
    release_frame: 824         # first frame at or after the release
    theta0: 2.626696           # rad (150.50 deg), resting angle
    trigger_accel: 20.213      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t05.csv
    experiment: 2
    load: 0                    # kg
    trial: 5
    release_time: 2.445159     # s after frame 1
    release_frame: 491         # first frame at or after the release
    theta0: 2.618478           # rad (150.03 deg), resting angle
    trigger_accel: 22.711      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t06.csv
    experiment: 2
    load: 1                    # kg
    trial: 6
    release_time: 2.428023     # s after frame 1
    release_frame: 487         # first frame at or after the release
    theta0: 2.611605           # rad (149.63 deg), resting angle
    trigger_accel: 23.402      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t07.csv
    experiment: 2
    load: 1                    # kg
    trial: 7
    release_time: 3.744579     # s after frame 1
    release_frame: 750         # first frame at or after the release
    theta0: 2.630674           # rad (150.73 deg), resting angle
    trigger_accel: 23.758      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t08.csv
    experiment: 2
    load: 1                    # kg
    trial: 8
    release_time: 3.359661     # s after frame 1
    release_frame: 673         # first frame at or after the release
    theta0: 2.645560           # rad (151.58 deg), resting angle
    trigger_accel: 19.867      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t09.csv
    experiment: 2
    load: 1                    # kg
    trial: 9
    release_time: 2.124466     # s after frame 1
    release_frame: 426         # first frame at or after the release
    theta0: 2.578679           # rad (147.75 deg), resting angle
    trigger_accel: 16.628      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t10.csv
    experiment: 2
    load: 1                    # kg
    trial: 10
    release_time: 4.003700     # s after frame 1
    release_frame: 802         # first frame at or after the release
    theta0: 2.617869           # rad (149.99 deg), resting angle
    trigger_accel: 17.581      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_2kg_t11.csv
    experiment: 2
    load: 2                    # kg
    trial: 11
    release_time: 4.501264     # s after frame 1
    release_frame: 902         # first frame at or after the release
    theta0: 2.627702           # rad (150.56 deg), resting angle
    trigger_accel: 18.718      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_2kg_t12.csv
    experiment: 2
    load: 2                    # kg
    trial: 12
    release_time: 3.182750     # s after frame 1
    release_frame: 638         # first frame at or after the release
    theta0: 2.627249           # rad (150.53 deg), resting angle
    trigger_accel: 20.486      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_2kg_t13.csv
    experiment: 2
    load: 2                    # kg
    trial: 13
    release_time: 4.583383     # s after frame 1
    release_frame: 918         # first frame at or after the release
    theta0: 2.638804           # rad (151.19 deg), resting angle
    trigger_accel: 19.402      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t14.csv
    experiment: 2
    load: 0                    # kg
    trial: 14
    release_time: 0.623673     # s after frame 1
    release_frame: 126         # first frame at or after the release
    theta0: 2.618795           # rad (150.05 deg), resting angle
    trigger_accel: 20.914      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t15.csv
    experiment: 2
    load: 0                    # kg
    trial: 15
    release_time: 3.606769     # s after frame 1
    release_frame: 723         # first frame at or after the release
    theta0: 2.639232           # rad (151.22 deg), resting angle
    trigger_accel: 17.896      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t16.csv
    experiment: 2
    load: 0                    # kg
    trial: 16
    release_time: 0.930418     # s after frame 1
    release_frame: 188         # first frame at or after the release
    theta0: 2.613881           # rad (149.76 deg), resting angle
    trigger_accel: 18.850      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t01.csv
    experiment: 3
    load: 0                    # kg
    trial: 1
    release_time: 1.514938     # s after frame 1
    release_frame: 304         # first frame at or after the release
    theta0: 0.803168           # rad (46.02 deg), resting angle
    trigger_accel: 17.385      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t02.csv
    experiment: 3
    load: 0                    # kg
    trial: 2
    release_time: 2.021377     # s after frame 1
    release_frame: 406         # first frame at or after the release
    theta0: 0.813560           # rad (46.61 deg), resting angle
    trigger_accel: 16.390      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t03.csv
    experiment: 3
    load: 0                    # kg
    trial: 3
    release_time: 4.324141     # s after frame 1
    release_frame: 866         # first frame at or after the release
    theta0: 0.787159           # rad (45.10 deg), resting angle
    trigger_accel: 16.011      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t04.csv
    experiment: 3
    load: 0                    # kg
    trial: 4
    release_time: 1.906447     # s after frame 1
    release_frame: 383         # first frame at or after the release
    theta0: 0.789675           # rad (45.25 deg), resting angle
    trigger_accel: 24.337      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t05.csv
    experiment: 3
    load: 0                    # kg
    trial: 5
    release_time: 4.694701     # s after frame 1
    release_frame: 940         # first frame at or after the release
    theta0: 0.778297           # rad (44.59 deg), resting angle
    trigger_accel: 16.456      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t06.csv
    experiment: 3
    load: 1                    # kg
    trial: 6
    release_time: 3.946168     # s after frame 1
    release_frame: 791         # first frame at or after the release
    theta0: 0.774360           # rad (44.37 deg), resting angle
    trigger_accel: 18.984      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t07.csv
    experiment: 3
    load: 1                    # kg
    trial: 7
    release_time: 2.222886     # s after frame 1
    release_frame: 446         # first frame at or after the release
    theta0: 0.791753           # rad (45.36 deg), resting angle
    trigger_accel: 19.331      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t08.csv
    experiment: 3
    load: 1                    # kg
    trial: 8
    release_time: 1.437802     # s after frame 1
    release_frame: 289         # first frame at or after the release
    theta0: 0.778873           # rad (44.63 deg), resting angle
    trigger_accel: 15.937      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t09.csv
    experiment: 3
    load: 1                    # kg
    trial: 9
    release_time: 2.283007     # s after frame 1
    release_frame: 458         # first frame at or after the release
    theta0: 0.778837           # rad (44.62 deg), resting angle
    trigger_accel: 20.533      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t10.csv
    experiment: 3
    load: 1                    # kg
    trial: 10
    release_time: 4.392474     # s after frame 1
    release_frame: 880         # first frame at or after the release
    theta0: 0.794000           # rad (45.49 deg), resting angle
    trigger_accel: 15.876      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_2kg_t11.csv
    experiment: 3
    load: 2                    # kg
    trial: 11
    release_time: 2.519215     # s after frame 1
    release_frame: 505         # first frame at or after the release
    theta0: 0.801108           # rad (45.90 deg), resting angle
    trigger_accel: 24.949      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_2kg_t12.csv
    experiment: 3
    load: 2                    # kg
    trial: 12
    release_time: 4.623490     # s after frame 1
    release_frame: 926         # first frame at or after the release
    theta0: 0.792865           # rad (45.43 deg), resting angle
    trigger_accel: 20.246      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_2kg_t13.csv
    experiment: 3
    load: 2                    # kg
    trial: 13
    release_time: 0.806013     # s after frame 1
    release_frame: 163         # first frame at or after the release
    theta0: 0.764740           # rad (43.82 deg), resting angle
    trigger_accel: 19.213      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t14.csv
    experiment: 3
    load: 0                    # kg
    trial: 14
    release_time: 2.669999     # s after frame 1
    release_frame: 535         # first frame at or after the release
    theta0: 0.795211           # rad (45.56 deg), resting angle
    trigger_accel: 22.411      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t15.csv
    experiment: 3
    load: 0                    # kg
    trial: 15
    release_time: 4.493147     # s after frame 1
    release_frame: 900         # first frame at or after the release
    theta0: 0.791701           # rad (45.36 deg), resting angle
    trigger_accel: 19.078      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t16.csv
    experiment: 3
    load: 0                    # kg
    trial: 16
    release_time: 2.196822     # s after frame 1
    release_frame: 441         # first frame at or after the release
    theta0: 0.807944           # rad (46.29 deg), resting angle
    trigger_accel: 23.297      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
