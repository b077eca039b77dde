# Manifest of a synthetic protocol written by armfit_synth: what each recording holds
# (release instant, resting angle, faults). Like the truth file it is the generator's
# hidden side: the fit must never read it.
synthetic: true
subject: P2
subject_file: "data/demo/joint_limit_stiffening.yaml"
truth_file: "data/demo/truth/joint_limit_stiffening.truth.yaml"
seed: 105
rate_hz: 200
frames: 2000        # per trial; frame k at (k - 1) / rate_hz
qc_window: 2      # s after the release: a gap here spoils the trial
format: angle      # t,theta files: 0.5 s of rest before the detected release, 2.5 s after
effects: [joint_limit_stiffening]  # hidden, see the truth file
trials:
  - file: exp1_0kg_t01.csv
    experiment: 1
    load: 0                    # kg
    trial: 1
    release_time: 4.406545     # s after frame 1
    release_frame: 883         # first frame at or after the release
    theta0: 1.562153           # rad (89.50 deg), resting angle
    trigger_accel: 16.182      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t02.csv
    experiment: 1
    load: 0                    # kg
    trial: 2
    release_time: 1.711921     # s after frame 1
    release_frame: 344         # first frame at or after the release
    theta0: 1.564361           # rad (89.63 deg), resting angle
    trigger_accel: 15.839      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t03.csv
    experiment: 1
    load: 0                    # kg
    trial: 3
    release_time: 4.176689     # s after frame 1
    release_frame: 837         # first frame at or after the release
    theta0: 1.543560           # rad (88.44 deg), resting angle
    trigger_accel: 19.398      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t04.csv
    experiment: 1
    load: 0                    # kg
    trial: 4
    release_time: 4.579163     # s after frame 1
    release_frame: 917         # first frame at or after the release
    theta0: 1.602196           # rad (91.80 deg), resting angle
    trigger_accel: 17.608      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t05.csv
    experiment: 1
    load: 0                    # kg
    trial: 5
    release_time: 4.288309     # s after frame 1
    release_frame: 859         # first frame at or after the release
    theta0: 1.583548           # rad (90.73 deg), resting angle
    trigger_accel: 16.083      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t06.csv
    experiment: 1
    load: 1                    # kg
    trial: 6
    release_time: 0.836740     # s after frame 1
    release_frame: 169         # first frame at or after the release
    theta0: 1.568499           # rad (89.87 deg), resting angle
    trigger_accel: 16.635      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t07.csv
    experiment: 1
    load: 1                    # kg
    trial: 7
    release_time: 0.841371     # s after frame 1
    release_frame: 170         # first frame at or after the release
    theta0: 1.538349           # rad (88.14 deg), resting angle
    trigger_accel: 16.118      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t08.csv
    experiment: 1
    load: 1                    # kg
    trial: 8
    release_time: 1.666377     # s after frame 1
    release_frame: 335         # first frame at or after the release
    theta0: 1.574367           # rad (90.20 deg), resting angle
    trigger_accel: 21.051      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t09.csv
    experiment: 1
    load: 1                    # kg
    trial: 9
    release_time: 3.523961     # s after frame 1
    release_frame: 706         # first frame at or after the release
    theta0: 1.557976           # rad (89.27 deg), resting angle
    trigger_accel: 21.214      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t10.csv
    experiment: 1
    load: 1                    # kg
    trial: 10
    release_time: 3.919321     # s after frame 1
    release_frame: 785         # first frame at or after the release
    theta0: 1.601121           # rad (91.74 deg), resting angle
    trigger_accel: 16.949      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_2kg_t11.csv
    experiment: 1
    load: 2                    # kg
    trial: 11
    release_time: 2.092114     # s after frame 1
    release_frame: 420         # first frame at or after the release
    theta0: 1.579286           # rad (90.49 deg), resting angle
    trigger_accel: 15.453      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_2kg_t12.csv
    experiment: 1
    load: 2                    # kg
    trial: 12
    release_time: 1.673857     # s after frame 1
    release_frame: 336         # first frame at or after the release
    theta0: 1.557179           # rad (89.22 deg), resting angle
    trigger_accel: 20.221      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_2kg_t13.csv
    experiment: 1
    load: 2                    # kg
    trial: 13
    release_time: 3.353265     # s after frame 1
    release_frame: 672         # first frame at or after the release
    theta0: 1.568964           # rad (89.90 deg), resting angle
    trigger_accel: 21.999      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t14.csv
    experiment: 1
    load: 0                    # kg
    trial: 14
    release_time: 2.079191     # s after frame 1
    release_frame: 417         # first frame at or after the release
    theta0: 1.541921           # rad (88.35 deg), resting angle
    trigger_accel: 17.150      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t15.csv
    experiment: 1
    load: 0                    # kg
    trial: 15
    release_time: 4.042347     # s after frame 1
    release_frame: 810         # first frame at or after the release
    theta0: 1.578175           # rad (90.42 deg), resting angle
    trigger_accel: 24.888      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t16.csv
    experiment: 1
    load: 0                    # kg
    trial: 16
    release_time: 3.492031     # s after frame 1
    release_frame: 700         # first frame at or after the release
    theta0: 1.572016           # rad (90.07 deg), resting angle
    trigger_accel: 22.606      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t01.csv
    experiment: 2
    load: 0                    # kg
    trial: 1
    release_time: 4.314663     # s after frame 1
    release_frame: 864         # first frame at or after the release
    theta0: 2.625664           # rad (150.44 deg), resting angle
    trigger_accel: 17.882      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t02.csv
    experiment: 2
    load: 0                    # kg
    trial: 2
    release_time: 1.846031     # s after frame 1
    release_frame: 371         # first frame at or after the release
    theta0: 2.644092           # rad (151.50 deg), resting angle
    trigger_accel: 18.484      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t03.csv
    experiment: 2
    load: 0                    # kg
    trial: 3
    release_time: 4.445147     # s after frame 1
    release_frame: 891         # first frame at or after the release
    theta0: 2.632250           # rad (150.82 deg), resting angle
    trigger_accel: 23.466      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t04.csv
    experiment: 2
    load: 0                    # kg
    trial: 4
    release_time: 1.870587     # s after frame 1
    release_frame: 376         # first frame at or after the release
    theta0: 2.618247           # rad (150.01 deg), resting angle
    trigger_accel: 20.487      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t05.csv
    experiment: 2
    load: 0                    # kg
    trial: 5
    release_time: 0.688327     # s after frame 1
    release_frame: 139         # first frame at or after the release
    theta0: 2.584692           # rad (148.09 deg), resting angle
    trigger_accel: 15.826      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t06.csv
    experiment: 2
    load: 1                    # kg
    trial: 6
    release_time: 3.395286     # s after frame 1
    release_frame: 681         # first frame at or after the release
    theta0: 2.613929           # rad (149.77 deg), resting angle
    trigger_accel: 17.252      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t07.csv
    experiment: 2
    load: 1                    # kg
    trial: 7
    release_time: 0.524614     # s after frame 1
    release_frame: 106         # first frame at or after the release
    theta0: 2.650022           # rad (151.84 deg), resting angle
    trigger_accel: 18.206      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t08.csv
    experiment: 2
    load: 1                    # kg
    trial: 8
    release_time: 1.347601     # s after frame 1
    release_frame: 271         # first frame at or after the release
    theta0: 2.608313           # rad (149.45 deg), resting angle
    trigger_accel: 23.864      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t09.csv
    experiment: 2
    load: 1                    # kg
    trial: 9
    release_time: 2.924369     # s after frame 1
    release_frame: 586         # first frame at or after the release
    theta0: 2.598171           # rad (148.86 deg), resting angle
    trigger_accel: 19.548      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t10.csv
    experiment: 2
    load: 1                    # kg
    trial: 10
    release_time: 3.558977     # s after frame 1
    release_frame: 713         # first frame at or after the release
    theta0: 2.648731           # rad (151.76 deg), resting angle
    trigger_accel: 17.129      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_2kg_t11.csv
    experiment: 2
    load: 2                    # kg
    trial: 11
    release_time: 2.448791     # s after frame 1
    release_frame: 491         # first frame at or after the release
    theta0: 2.603463           # rad (149.17 deg), resting angle
    trigger_accel: 17.246      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_2kg_t12.csv
    experiment: 2
    load: 2                    # kg
    trial: 12
    release_time: 3.300525     # s after frame 1
    release_frame: 662         # first frame at or after the release
    theta0: 2.618690           # rad (150.04 deg), resting angle
    trigger_accel: 22.104      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_2kg_t13.csv
    experiment: 2
    load: 2                    # kg
    trial: 13
    release_time: 1.285592     # s after frame 1
    release_frame: 259         # first frame at or after the release
    theta0: 2.622759           # rad (150.27 deg), resting angle
    trigger_accel: 21.108      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t14.csv
    experiment: 2
    load: 0                    # kg
    trial: 14
    release_time: 2.794246     # s after frame 1
    release_frame: 560         # first frame at or after the release
    theta0: 2.609329           # rad (149.50 deg), resting angle
    trigger_accel: 17.434      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t15.csv
    experiment: 2
    load: 0                    # kg
    trial: 15
    release_time: 2.173027     # s after frame 1
    release_frame: 436         # first frame at or after the release
    theta0: 2.606795           # rad (149.36 deg), resting angle
    trigger_accel: 23.878      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t16.csv
    experiment: 2
    load: 0                    # kg
    trial: 16
    release_time: 4.534264     # s after frame 1
    release_frame: 908         # first frame at or after the release
    theta0: 2.620021           # rad (150.12 deg), resting angle
    trigger_accel: 22.527      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t01.csv
    experiment: 3
    load: 0                    # kg
    trial: 1
    release_time: 2.674095     # s after frame 1
    release_frame: 536         # first frame at or after the release
    theta0: 0.788545           # rad (45.18 deg), resting angle
    trigger_accel: 17.439      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t02.csv
    experiment: 3
    load: 0                    # kg
    trial: 2
    release_time: 1.858152     # s after frame 1
    release_frame: 373         # first frame at or after the release
    theta0: 0.782558           # rad (44.84 deg), resting angle
    trigger_accel: 16.735      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t03.csv
    experiment: 3
    load: 0                    # kg
    trial: 3
    release_time: 3.103394     # s after frame 1
    release_frame: 622         # first frame at or after the release
    theta0: 0.804006           # rad (46.07 deg), resting angle
    trigger_accel: 24.046      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t04.csv
    experiment: 3
    load: 0                    # kg
    trial: 4
    release_time: 3.583293     # s after frame 1
    release_frame: 718         # first frame at or after the release
    theta0: 0.771984           # rad (44.23 deg), resting angle
    trigger_accel: 16.357      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t05.csv
    experiment: 3
    load: 0                    # kg
    trial: 5
    release_time: 0.625289     # s after frame 1
    release_frame: 127         # first frame at or after the release
    theta0: 0.799948           # rad (45.83 deg), resting angle
    trigger_accel: 22.260      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t06.csv
    experiment: 3
    load: 1                    # kg
    trial: 6
    release_time: 1.385804     # s after frame 1
    release_frame: 279         # first frame at or after the release
    theta0: 0.773629           # rad (44.33 deg), resting angle
    trigger_accel: 20.389      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t07.csv
    experiment: 3
    load: 1                    # kg
    trial: 7
    release_time: 1.656911     # s after frame 1
    release_frame: 333         # first frame at or after the release
    theta0: 0.807484           # rad (46.27 deg), resting angle
    trigger_accel: 21.103      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t08.csv
    experiment: 3
    load: 1                    # kg
    trial: 8
    release_time: 3.472076     # s after frame 1
    release_frame: 696         # first frame at or after the release
    theta0: 0.772617           # rad (44.27 deg), resting angle
    trigger_accel: 19.199      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t09.csv
    experiment: 3
    load: 1                    # kg
    trial: 9
    release_time: 2.509983     # s after frame 1
    release_frame: 503         # first frame at or after the release
    theta0: 0.797626           # rad (45.70 deg), resting angle
    trigger_accel: 19.366      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t10.csv
    experiment: 3
    load: 1                    # kg
    trial: 10
    release_time: 2.463058     # s after frame 1
    release_frame: 494         # first frame at or after the release
    theta0: 0.795139           # rad (45.56 deg), resting angle
    trigger_accel: 17.607      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_2kg_t11.csv
    experiment: 3
    load: 2                    # kg
    trial: 11
    release_time: 3.201508     # s after frame 1
    release_frame: 642         # first frame at or after the release
    theta0: 0.833699           # rad (47.77 deg), resting angle
    trigger_accel: 19.550      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_2kg_t12.csv
    experiment: 3
    load: 2                    # kg
    trial: 12
    release_time: 0.715586     # s after frame 1
    release_frame: 145         # first frame at or after the release
    theta0: 0.761697           # rad (43.64 deg), resting angle
    trigger_accel: 21.383      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_2kg_t13.csv
    experiment: 3
    load: 2                    # kg
    trial: 13
    release_time: 0.583485     # s after frame 1
    release_frame: 118         # first frame at or after the release
    theta0: 0.805798           # rad (46.17 deg), resting angle
    trigger_accel: 19.907      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t14.csv
    experiment: 3
    load: 0                    # kg
    trial: 14
    release_time: 4.302004     # s after frame 1
    release_frame: 862         # first frame at or after the release
    theta0: 0.791632           # rad (45.36 deg), resting angle
    trigger_accel: 17.348      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t15.csv
    experiment: 3
    load: 0                    # kg
    trial: 15
    release_time: 3.649364     # s after frame 1
    release_frame: 731         # first frame at or after the release
    theta0: 0.787746           # rad (45.13 deg), resting angle
    trigger_accel: 24.893      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t16.csv
    experiment: 3
    load: 0                    # kg
    trial: 16
    release_time: 2.833659     # s after frame 1
    release_frame: 568         # first frame at or after the release
    theta0: 0.805523           # rad (46.15 deg), resting angle
    trigger_accel: 18.468      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
