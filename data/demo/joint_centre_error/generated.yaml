# Manifest of a synthetic protocol written by armfit_synth: what each recording holds
# (release instant, resting angle, faults). Like the truth file it is the generator's
# hidden side: the fit must never read it.
synthetic: true
subject: P4
subject_file: "data/demo/joint_centre_error.yaml"
truth_file: "data/demo/truth/joint_centre_error.truth.yaml"
seed: 118
rate_hz: 200
frames: 2000        # per trial; frame k at (k - 1) / rate_hz
qc_window: 2      # s after the release: a gap here spoils the trial
format: angle      # t,theta files: 0.5 s of rest before the detected release, 2.5 s after
effects: [joint_centre_error]  # hidden, see the truth file
trials:
  - file: exp1_0kg_t01.csv
    experiment: 1
    load: 0                    # kg
    trial: 1
    release_time: 4.498556     # s after frame 1
    release_frame: 901         # first frame at or after the release
    theta0: 1.576326           # rad (90.32 deg), resting angle
    trigger_accel: 19.710      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t02.csv
    experiment: 1
    load: 0                    # kg
    trial: 2
    release_time: 0.509325     # s after frame 1
    release_frame: 103         # first frame at or after the release
    theta0: 1.566828           # rad (89.77 deg), resting angle
    trigger_accel: 18.941      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t03.csv
    experiment: 1
    load: 0                    # kg
    trial: 3
    release_time: 2.161990     # s after frame 1
    release_frame: 434         # first frame at or after the release
    theta0: 1.560732           # rad (89.42 deg), resting angle
    trigger_accel: 17.297      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t04.csv
    experiment: 1
    load: 0                    # kg
    trial: 4
    release_time: 2.203460     # s after frame 1
    release_frame: 442         # first frame at or after the release
    theta0: 1.571114           # rad (90.02 deg), resting angle
    trigger_accel: 19.187      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t05.csv
    experiment: 1
    load: 0                    # kg
    trial: 5
    release_time: 0.783318     # s after frame 1
    release_frame: 158         # first frame at or after the release
    theta0: 1.559135           # rad (89.33 deg), resting angle
    trigger_accel: 19.944      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t06.csv
    experiment: 1
    load: 1                    # kg
    trial: 6
    release_time: 1.471201     # s after frame 1
    release_frame: 296         # first frame at or after the release
    theta0: 1.576399           # rad (90.32 deg), resting angle
    trigger_accel: 23.532      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t07.csv
    experiment: 1
    load: 1                    # kg
    trial: 7
    release_time: 1.336374     # s after frame 1
    release_frame: 269         # first frame at or after the release
    theta0: 1.542723           # rad (88.39 deg), resting angle
    trigger_accel: 20.485      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t08.csv
    experiment: 1
    load: 1                    # kg
    trial: 8
    release_time: 4.984488     # s after frame 1
    release_frame: 998         # first frame at or after the release
    theta0: 1.610744           # rad (92.29 deg), resting angle
    trigger_accel: 23.861      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t09.csv
    experiment: 1
    load: 1                    # kg
    trial: 9
    release_time: 2.629218     # s after frame 1
    release_frame: 527         # first frame at or after the release
    theta0: 1.559974           # rad (89.38 deg), resting angle
    trigger_accel: 20.480      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t10.csv
    experiment: 1
    load: 1                    # kg
    trial: 10
    release_time: 1.033585     # s after frame 1
    release_frame: 208         # first frame at or after the release
    theta0: 1.562473           # rad (89.52 deg), resting angle
    trigger_accel: 23.315      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_2kg_t11.csv
    experiment: 1
    load: 2                    # kg
    trial: 11
    release_time: 4.684960     # s after frame 1
    release_frame: 938         # first frame at or after the release
    theta0: 1.581770           # rad (90.63 deg), resting angle
    trigger_accel: 20.929      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_2kg_t12.csv
    experiment: 1
    load: 2                    # kg
    trial: 12
    release_time: 2.204824     # s after frame 1
    release_frame: 442         # first frame at or after the release
    theta0: 1.548855           # rad (88.74 deg), resting angle
    trigger_accel: 18.886      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_2kg_t13.csv
    experiment: 1
    load: 2                    # kg
    trial: 13
    release_time: 2.372069     # s after frame 1
    release_frame: 476         # first frame at or after the release
    theta0: 1.557185           # rad (89.22 deg), resting angle
    trigger_accel: 22.067      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t14.csv
    experiment: 1
    load: 0                    # kg
    trial: 14
    release_time: 0.677767     # s after frame 1
    release_frame: 137         # first frame at or after the release
    theta0: 1.547999           # rad (88.69 deg), resting angle
    trigger_accel: 18.501      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t15.csv
    experiment: 1
    load: 0                    # kg
    trial: 15
    release_time: 3.904180     # s after frame 1
    release_frame: 782         # first frame at or after the release
    theta0: 1.558790           # rad (89.31 deg), resting angle
    trigger_accel: 15.138      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t16.csv
    experiment: 1
    load: 0                    # kg
    trial: 16
    release_time: 1.117505     # s after frame 1
    release_frame: 225         # first frame at or after the release
    theta0: 1.592955           # rad (91.27 deg), resting angle
    trigger_accel: 17.361      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t01.csv
    experiment: 2
    load: 0                    # kg
    trial: 1
    release_time: 4.002901     # s after frame 1
    release_frame: 802         # first frame at or after the release
    theta0: 2.632465           # rad (150.83 deg), resting angle
    trigger_accel: 20.045      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t02.csv
    experiment: 2
    load: 0                    # kg
    trial: 2
    release_time: 0.723663     # s after frame 1
    release_frame: 146         # first frame at or after the release
    theta0: 2.591959           # rad (148.51 deg), resting angle
    trigger_accel: 15.935      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t03.csv
    experiment: 2
    load: 0                    # kg
    trial: 3
    release_time: 1.390969     # s after frame 1
    release_frame: 280         # first frame at or after the release
    theta0: 2.635877           # rad (151.02 deg), resting angle
    trigger_accel: 20.930      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t04.csv
    experiment: 2
    load: 0                    # kg
    trial: 4
    release_time: 2.921593     # s after frame 1
    release_frame: 586         # first frame at or after the release
    theta0: 2.630957           # rad (150.74 deg), resting angle
    trigger_accel: 20.947      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t05.csv
    experiment: 2
    load: 0                    # kg
    trial: 5
    release_time: 3.604004     # s after frame 1
    release_frame: 722         # first frame at or after the release
    theta0: 2.612317           # rad (149.67 deg), resting angle
    trigger_accel: 21.861      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t06.csv
    experiment: 2
    load: 1                    # kg
    trial: 6
    release_time: 3.331817     # s after frame 1
    release_frame: 668         # first frame at or after the release
    theta0: 2.604859           # rad (149.25 deg), resting angle
    trigger_accel: 21.827      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t07.csv
    experiment: 2
    load: 1                    # kg
    trial: 7
    release_time: 4.786537     # s after frame 1
    release_frame: 959         # first frame at or after the release
    theta0: 2.586272           # rad (148.18 deg), resting angle
    trigger_accel: 19.630      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t08.csv
    experiment: 2
    load: 1                    # kg
    trial: 8
    release_time: 3.459108     # s after frame 1
    release_frame: 693         # first frame at or after the release
    theta0: 2.611159           # rad (149.61 deg), resting angle
    trigger_accel: 22.542      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t09.csv
    experiment: 2
    load: 1                    # kg
    trial: 9
    release_time: 1.163594     # s after frame 1
    release_frame: 234         # first frame at or after the release
    theta0: 2.650476           # rad (151.86 deg), resting angle
    trigger_accel: 24.992      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t10.csv
    experiment: 2
    load: 1                    # kg
    trial: 10
    release_time: 4.974808     # s after frame 1
    release_frame: 996         # first frame at or after the release
    theta0: 2.609822           # rad (149.53 deg), resting angle
    trigger_accel: 23.894      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_2kg_t11.csv
    experiment: 2
    load: 2                    # kg
    trial: 11
    release_time: 2.492055     # s after frame 1
    release_frame: 500         # first frame at or after the release
    theta0: 2.622019           # rad (150.23 deg), resting angle
    trigger_accel: 24.969      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_2kg_t12.csv
    experiment: 2
    load: 2                    # kg
    trial: 12
    release_time: 4.092391     # s after frame 1
    release_frame: 820         # first frame at or after the release
    theta0: 2.613602           # rad (149.75 deg), resting angle
    trigger_accel: 20.781      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_2kg_t13.csv
    experiment: 2
    load: 2                    # kg
    trial: 13
    release_time: 3.630114     # s after frame 1
    release_frame: 728         # first frame at or after the release
    theta0: 2.628366           # rad (150.59 deg), resting angle
    trigger_accel: 15.537      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t14.csv
    experiment: 2
    load: 0                    # kg
    trial: 14
    release_time: 1.452317     # s after frame 1
    release_frame: 292         # first frame at or after the release
    theta0: 2.581405           # rad (147.90 deg), resting angle
    trigger_accel: 21.037      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t15.csv
    experiment: 2
    load: 0                    # kg
    trial: 15
    release_time: 4.989501     # s after frame 1
    release_frame: 999         # first frame at or after the release
    theta0: 2.625617           # rad (150.44 deg), resting angle
    trigger_accel: 24.527      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t16.csv
    experiment: 2
    load: 0                    # kg
    trial: 16
    release_time: 4.981457     # s after frame 1
    release_frame: 998         # first frame at or after the release
    theta0: 2.598298           # rad (148.87 deg), resting angle
    trigger_accel: 21.186      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t01.csv
    experiment: 3
    load: 0                    # kg
    trial: 1
    release_time: 1.136426     # s after frame 1
    release_frame: 229         # first frame at or after the release
    theta0: 0.800714           # rad (45.88 deg), resting angle
    trigger_accel: 17.301      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t02.csv
    experiment: 3
    load: 0                    # kg
    trial: 2
    release_time: 2.119572     # s after frame 1
    release_frame: 425         # first frame at or after the release
    theta0: 0.772988           # rad (44.29 deg), resting angle
    trigger_accel: 24.311      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t03.csv
    experiment: 3
    load: 0                    # kg
    trial: 3
    release_time: 4.785475     # s after frame 1
    release_frame: 959         # first frame at or after the release
    theta0: 0.820135           # rad (46.99 deg), resting angle
    trigger_accel: 19.401      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t04.csv
    experiment: 3
    load: 0                    # kg
    trial: 4
    release_time: 1.900877     # s after frame 1
    release_frame: 382         # first frame at or after the release
    theta0: 0.772876           # rad (44.28 deg), resting angle
    trigger_accel: 18.965      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t05.csv
    experiment: 3
    load: 0                    # kg
    trial: 5
    release_time: 4.527016     # s after frame 1
    release_frame: 907         # first frame at or after the release
    theta0: 0.809916           # rad (46.40 deg), resting angle
    trigger_accel: 21.774      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t06.csv
    experiment: 3
    load: 1                    # kg
    trial: 6
    release_time: 1.165380     # s after frame 1
    release_frame: 235         # first frame at or after the release
    theta0: 0.787035           # rad (45.09 deg), resting angle
    trigger_accel: 18.787      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t07.csv
    experiment: 3
    load: 1                    # kg
    trial: 7
    release_time: 2.033288     # s after frame 1
    release_frame: 408         # first frame at or after the release
    theta0: 0.759151           # rad (43.50 deg), resting angle
    trigger_accel: 16.205      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t08.csv
    experiment: 3
    load: 1                    # kg
    trial: 8
    release_time: 1.093736     # s after frame 1
    release_frame: 220         # first frame at or after the release
    theta0: 0.818925           # rad (46.92 deg), resting angle
    trigger_accel: 17.106      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t09.csv
    experiment: 3
    load: 1                    # kg
    trial: 9
    release_time: 4.219065     # s after frame 1
    release_frame: 845         # first frame at or after the release
    theta0: 0.777968           # rad (44.57 deg), resting angle
    trigger_accel: 19.316      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t10.csv
    experiment: 3
    load: 1                    # kg
    trial: 10
    release_time: 2.038881     # s after frame 1
    release_frame: 409         # first frame at or after the release
    theta0: 0.779295           # rad (44.65 deg), resting angle
    trigger_accel: 15.522      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_2kg_t11.csv
    experiment: 3
    load: 2                    # kg
    trial: 11
    release_time: 1.374578     # s after frame 1
    release_frame: 276         # first frame at or after the release
    theta0: 0.786061           # rad (45.04 deg), resting angle
    trigger_accel: 18.280      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_2kg_t12.csv
    experiment: 3
    load: 2                    # kg
    trial: 12
    release_time: 1.201216     # s after frame 1
    release_frame: 242         # first frame at or after the release
    theta0: 0.786640           # rad (45.07 deg), resting angle
    trigger_accel: 20.828      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_2kg_t13.csv
    experiment: 3
    load: 2                    # kg
    trial: 13
    release_time: 2.816952     # s after frame 1
    release_frame: 565         # first frame at or after the release
    theta0: 0.775151           # rad (44.41 deg), resting angle
    trigger_accel: 17.476      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t14.csv
    experiment: 3
    load: 0                    # kg
    trial: 14
    release_time: 4.947567     # s after frame 1
    release_frame: 991         # first frame at or after the release
    theta0: 0.766250           # rad (43.90 deg), resting angle
    trigger_accel: 18.518      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t15.csv
    experiment: 3
    load: 0                    # kg
    trial: 15
    release_time: 0.794759     # s after frame 1
    release_frame: 160         # first frame at or after the release
    theta0: 0.776785           # rad (44.51 deg), resting angle
    trigger_accel: 23.211      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t16.csv
    experiment: 3
    load: 0                    # kg
    trial: 16
    release_time: 1.245845     # s after frame 1
    release_frame: 251         # first frame at or after the release
    theta0: 0.801621           # rad (45.93 deg), resting angle
    trigger_accel: 17.618      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
