# Manifest of a synthetic protocol written by armfit_synth: what each recording holds
# (release instant, resting angle, faults). Like the truth file it is the generator's
# hidden side: the fit must never read it.
synthetic: true
subject: P4
subject_file: "data/demo/fading_muscle_tone.yaml"
truth_file: "data/demo/truth/fading_muscle_tone.truth.yaml"
seed: 116
rate_hz: 200
frames: 2000        # per trial; frame k at (k - 1) / rate_hz
qc_window: 2      # s after the release: a gap here spoils the trial
format: angle      # t,theta files: 0.5 s of rest before the detected release, 2.5 s after
effects: [fading_muscle_tone]  # hidden, see the truth file
trials:
  - file: exp1_0kg_t01.csv
    experiment: 1
    load: 0                    # kg
    trial: 1
    release_time: 2.006206     # s after frame 1
    release_frame: 403         # first frame at or after the release
    theta0: 1.566269           # rad (89.74 deg), resting angle
    trigger_accel: 16.105      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t02.csv
    experiment: 1
    load: 0                    # kg
    trial: 2
    release_time: 3.186704     # s after frame 1
    release_frame: 639         # first frame at or after the release
    theta0: 1.561601           # rad (89.47 deg), resting angle
    trigger_accel: 21.835      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t03.csv
    experiment: 1
    load: 0                    # kg
    trial: 3
    release_time: 1.417969     # s after frame 1
    release_frame: 285         # first frame at or after the release
    theta0: 1.564084           # rad (89.62 deg), resting angle
    trigger_accel: 16.616      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t04.csv
    experiment: 1
    load: 0                    # kg
    trial: 4
    release_time: 1.704005     # s after frame 1
    release_frame: 342         # first frame at or after the release
    theta0: 1.542379           # rad (88.37 deg), resting angle
    trigger_accel: 17.838      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t05.csv
    experiment: 1
    load: 0                    # kg
    trial: 5
    release_time: 1.359297     # s after frame 1
    release_frame: 273         # first frame at or after the release
    theta0: 1.561189           # rad (89.45 deg), resting angle
    trigger_accel: 17.473      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t06.csv
    experiment: 1
    load: 1                    # kg
    trial: 6
    release_time: 0.869538     # s after frame 1
    release_frame: 175         # first frame at or after the release
    theta0: 1.578422           # rad (90.44 deg), resting angle
    trigger_accel: 22.192      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t07.csv
    experiment: 1
    load: 1                    # kg
    trial: 7
    release_time: 2.388815     # s after frame 1
    release_frame: 479         # first frame at or after the release
    theta0: 1.584231           # rad (90.77 deg), resting angle
    trigger_accel: 21.499      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t08.csv
    experiment: 1
    load: 1                    # kg
    trial: 8
    release_time: 1.138453     # s after frame 1
    release_frame: 229         # first frame at or after the release
    theta0: 1.585999           # rad (90.87 deg), resting angle
    trigger_accel: 23.080      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t09.csv
    experiment: 1
    load: 1                    # kg
    trial: 9
    release_time: 1.838622     # s after frame 1
    release_frame: 369         # first frame at or after the release
    theta0: 1.574952           # rad (90.24 deg), resting angle
    trigger_accel: 20.560      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t10.csv
    experiment: 1
    load: 1                    # kg
    trial: 10
    release_time: 1.629689     # s after frame 1
    release_frame: 327         # first frame at or after the release
    theta0: 1.555198           # rad (89.11 deg), resting angle
    trigger_accel: 21.657      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_2kg_t11.csv
    experiment: 1
    load: 2                    # kg
    trial: 11
    release_time: 1.905007     # s after frame 1
    release_frame: 383         # first frame at or after the release
    theta0: 1.568919           # rad (89.89 deg), resting angle
    trigger_accel: 17.727      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_2kg_t12.csv
    experiment: 1
    load: 2                    # kg
    trial: 12
    release_time: 3.686152     # s after frame 1
    release_frame: 739         # first frame at or after the release
    theta0: 1.549092           # rad (88.76 deg), resting angle
    trigger_accel: 21.377      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_2kg_t13.csv
    experiment: 1
    load: 2                    # kg
    trial: 13
    release_time: 2.941449     # s after frame 1
    release_frame: 590         # first frame at or after the release
    theta0: 1.575354           # rad (90.26 deg), resting angle
    trigger_accel: 23.314      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t14.csv
    experiment: 1
    load: 0                    # kg
    trial: 14
    release_time: 1.091147     # s after frame 1
    release_frame: 220         # first frame at or after the release
    theta0: 1.589491           # rad (91.07 deg), resting angle
    trigger_accel: 23.139      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t15.csv
    experiment: 1
    load: 0                    # kg
    trial: 15
    release_time: 1.499258     # s after frame 1
    release_frame: 301         # first frame at or after the release
    theta0: 1.553062           # rad (88.98 deg), resting angle
    trigger_accel: 22.628      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t16.csv
    experiment: 1
    load: 0                    # kg
    trial: 16
    release_time: 3.255025     # s after frame 1
    release_frame: 653         # first frame at or after the release
    theta0: 1.570749           # rad (90.00 deg), resting angle
    trigger_accel: 20.140      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t01.csv
    experiment: 2
    load: 0                    # kg
    trial: 1
    release_time: 3.408545     # s after frame 1
    release_frame: 683         # first frame at or after the release
    theta0: 2.644313           # rad (151.51 deg), resting angle
    trigger_accel: 23.482      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t02.csv
    experiment: 2
    load: 0                    # kg
    trial: 2
    release_time: 4.015719     # s after frame 1
    release_frame: 805         # first frame at or after the release
    theta0: 2.648241           # rad (151.73 deg), resting angle
    trigger_accel: 23.265      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t03.csv
    experiment: 2
    load: 0                    # kg
    trial: 3
    release_time: 4.370281     # s after frame 1
    release_frame: 876         # first frame at or after the release
    theta0: 2.623600           # rad (150.32 deg), resting angle
    trigger_accel: 16.776      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t04.csv
    experiment: 2
    load: 0                    # kg
    trial: 4
    release_time: 2.663806     # s after frame 1
    release_frame: 534         # first frame at or after the release
    theta0: 2.621718           # rad (150.21 deg), resting angle
    trigger_accel: 18.420      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t05.csv
    experiment: 2
    load: 0                    # kg
    trial: 5
    release_time: 3.986884     # s after frame 1
    release_frame: 799         # first frame at or after the release
    theta0: 2.657880           # rad (152.29 deg), resting angle
    trigger_accel: 16.080      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t06.csv
    experiment: 2
    load: 1                    # kg
    trial: 6
    release_time: 3.989519     # s after frame 1
    release_frame: 799         # first frame at or after the release
    theta0: 2.621987           # rad (150.23 deg), resting angle
    trigger_accel: 21.613      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t07.csv
    experiment: 2
    load: 1                    # kg
    trial: 7
    release_time: 2.801887     # s after frame 1
    release_frame: 562         # first frame at or after the release
    theta0: 2.604447           # rad (149.22 deg), resting angle
    trigger_accel: 15.672      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t08.csv
    experiment: 2
    load: 1                    # kg
    trial: 8
    release_time: 3.651102     # s after frame 1
    release_frame: 732         # first frame at or after the release
    theta0: 2.590625           # rad (148.43 deg), resting angle
    trigger_accel: 16.429      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t09.csv
    experiment: 2
    load: 1                    # kg
    trial: 9
    release_time: 0.906203     # s after frame 1
    release_frame: 183         # first frame at or after the release
    theta0: 2.639790           # rad (151.25 deg), resting angle
    trigger_accel: 18.609      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t10.csv
    experiment: 2
    load: 1                    # kg
    trial: 10
    release_time: 3.631549     # s after frame 1
    release_frame: 728         # first frame at or after the release
    theta0: 2.637659           # rad (151.13 deg), resting angle
    trigger_accel: 18.943      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_2kg_t11.csv
    experiment: 2
    load: 2                    # kg
    trial: 11
    release_time: 2.173618     # s after frame 1
    release_frame: 436         # first frame at or after the release
    theta0: 2.636702           # rad (151.07 deg), resting angle
    trigger_accel: 22.514      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_2kg_t12.csv
    experiment: 2
    load: 2                    # kg
    trial: 12
    release_time: 0.528083     # s after frame 1
    release_frame: 107         # first frame at or after the release
    theta0: 2.633844           # rad (150.91 deg), resting angle
    trigger_accel: 20.204      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_2kg_t13.csv
    experiment: 2
    load: 2                    # kg
    trial: 13
    release_time: 4.622787     # s after frame 1
    release_frame: 926         # first frame at or after the release
    theta0: 2.597900           # rad (148.85 deg), resting angle
    trigger_accel: 23.601      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t14.csv
    experiment: 2
    load: 0                    # kg
    trial: 14
    release_time: 3.606672     # s after frame 1
    release_frame: 723         # first frame at or after the release
    theta0: 2.626846           # rad (150.51 deg), resting angle
    trigger_accel: 22.120      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t15.csv
    experiment: 2
    load: 0                    # kg
    trial: 15
    release_time: 1.525533     # s after frame 1
    release_frame: 307         # first frame at or after the release
    theta0: 2.641755           # rad (151.36 deg), resting angle
    trigger_accel: 23.419      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t16.csv
    experiment: 2
    load: 0                    # kg
    trial: 16
    release_time: 3.621472     # s after frame 1
    release_frame: 726         # first frame at or after the release
    theta0: 2.619592           # rad (150.09 deg), resting angle
    trigger_accel: 20.540      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t01.csv
    experiment: 3
    load: 0                    # kg
    trial: 1
    release_time: 2.874281     # s after frame 1
    release_frame: 576         # first frame at or after the release
    theta0: 0.821471           # rad (47.07 deg), resting angle
    trigger_accel: 17.646      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t02.csv
    experiment: 3
    load: 0                    # kg
    trial: 2
    release_time: 2.238574     # s after frame 1
    release_frame: 449         # first frame at or after the release
    theta0: 0.799354           # rad (45.80 deg), resting angle
    trigger_accel: 21.316      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t03.csv
    experiment: 3
    load: 0                    # kg
    trial: 3
    release_time: 4.362783     # s after frame 1
    release_frame: 874         # first frame at or after the release
    theta0: 0.781092           # rad (44.75 deg), resting angle
    trigger_accel: 22.177      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t04.csv
    experiment: 3
    load: 0                    # kg
    trial: 4
    release_time: 1.681070     # s after frame 1
    release_frame: 338         # first frame at or after the release
    theta0: 0.760681           # rad (43.58 deg), resting angle
    trigger_accel: 20.266      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t05.csv
    experiment: 3
    load: 0                    # kg
    trial: 5
    release_time: 4.457848     # s after frame 1
    release_frame: 893         # first frame at or after the release
    theta0: 0.777621           # rad (44.55 deg), resting angle
    trigger_accel: 24.939      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t06.csv
    experiment: 3
    load: 1                    # kg
    trial: 6
    release_time: 4.136442     # s after frame 1
    release_frame: 829         # first frame at or after the release
    theta0: 0.796833           # rad (45.66 deg), resting angle
    trigger_accel: 15.956      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t07.csv
    experiment: 3
    load: 1                    # kg
    trial: 7
    release_time: 4.984692     # s after frame 1
    release_frame: 998         # first frame at or after the release
    theta0: 0.786807           # rad (45.08 deg), resting angle
    trigger_accel: 21.693      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t08.csv
    experiment: 3
    load: 1                    # kg
    trial: 8
    release_time: 4.995981     # s after frame 1
    release_frame: 1001        # first frame at or after the release
    theta0: 0.813337           # rad (46.60 deg), resting angle
    trigger_accel: 19.331      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t09.csv
    experiment: 3
    load: 1                    # kg
    trial: 9
    release_time: 4.393192     # s after frame 1
    release_frame: 880         # first frame at or after the release
    theta0: 0.783924           # rad (44.92 deg), resting angle
    trigger_accel: 24.646      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t10.csv
    experiment: 3
    load: 1                    # kg
    trial: 10
    release_time: 1.127837     # s after frame 1
    release_frame: 227         # first frame at or after the release
    theta0: 0.771388           # rad (44.20 deg), resting angle
    trigger_accel: 19.161      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_2kg_t11.csv
    experiment: 3
    load: 2                    # kg
    trial: 11
    release_time: 3.961944     # s after frame 1
    release_frame: 794         # first frame at or after the release
    theta0: 0.755175           # rad (43.27 deg), resting angle
    trigger_accel: 18.348      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_2kg_t12.csv
    experiment: 3
    load: 2                    # kg
    trial: 12
    release_time: 4.059156     # s after frame 1
    release_frame: 813         # first frame at or after the release
    theta0: 0.784352           # rad (44.94 deg), resting angle
    trigger_accel: 15.032      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_2kg_t13.csv
    experiment: 3
    load: 2                    # kg
    trial: 13
    release_time: 3.938334     # s after frame 1
    release_frame: 789         # first frame at or after the release
    theta0: 0.785174           # rad (44.99 deg), resting angle
    trigger_accel: 16.030      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t14.csv
    experiment: 3
    load: 0                    # kg
    trial: 14
    release_time: 4.893573     # s after frame 1
    release_frame: 980         # first frame at or after the release
    theta0: 0.751277           # rad (43.04 deg), resting angle
    trigger_accel: 21.700      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t15.csv
    experiment: 3
    load: 0                    # kg
    trial: 15
    release_time: 1.672519     # s after frame 1
    release_frame: 336         # first frame at or after the release
    theta0: 0.784856           # rad (44.97 deg), resting angle
    trigger_accel: 15.621      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t16.csv
    experiment: 3
    load: 0                    # kg
    trial: 16
    release_time: 1.751814     # s after frame 1
    release_frame: 352         # first frame at or after the release
    theta0: 0.806801           # rad (46.23 deg), resting angle
    trigger_accel: 20.099      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
