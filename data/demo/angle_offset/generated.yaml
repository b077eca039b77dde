# Manifest of a synthetic protocol written by armfit_synth: what each recording holds
# (release instant, resting angle, faults). Like the truth file it is the generator's
# hidden side: the fit must never read it.
synthetic: true
subject: P4
subject_file: "data/demo/angle_offset.yaml"
truth_file: "data/demo/truth/angle_offset.truth.yaml"
seed: 114
rate_hz: 200
frames: 2000        # per trial; frame k at (k - 1) / rate_hz
qc_window: 2      # s after the release: a gap here spoils the trial
format: angle      # t,theta files: 0.5 s of rest before the detected release, 2.5 s after
effects: [angle_offset]  # hidden, see the truth file
trials:
  - file: exp1_0kg_t01.csv
    experiment: 1
    load: 0                    # kg
    trial: 1
    release_time: 0.998874     # s after frame 1
    release_frame: 201         # first frame at or after the release
    theta0: 1.590639           # rad (91.14 deg), resting angle
    trigger_accel: 20.941      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t02.csv
    experiment: 1
    load: 0                    # kg
    trial: 2
    release_time: 3.439499     # s after frame 1
    release_frame: 689         # first frame at or after the release
    theta0: 1.567354           # rad (89.80 deg), resting angle
    trigger_accel: 16.905      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t03.csv
    experiment: 1
    load: 0                    # kg
    trial: 3
    release_time: 3.483571     # s after frame 1
    release_frame: 698         # first frame at or after the release
    theta0: 1.546719           # rad (88.62 deg), resting angle
    trigger_accel: 23.981      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t04.csv
    experiment: 1
    load: 0                    # kg
    trial: 4
    release_time: 1.106915     # s after frame 1
    release_frame: 223         # first frame at or after the release
    theta0: 1.591576           # rad (91.19 deg), resting angle
    trigger_accel: 18.698      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t05.csv
    experiment: 1
    load: 0                    # kg
    trial: 5
    release_time: 2.314202     # s after frame 1
    release_frame: 464         # first frame at or after the release
    theta0: 1.566716           # rad (89.77 deg), resting angle
    trigger_accel: 17.272      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t06.csv
    experiment: 1
    load: 1                    # kg
    trial: 6
    release_time: 3.153480     # s after frame 1
    release_frame: 632         # first frame at or after the release
    theta0: 1.568775           # rad (89.88 deg), resting angle
    trigger_accel: 20.114      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t07.csv
    experiment: 1
    load: 1                    # kg
    trial: 7
    release_time: 4.234009     # s after frame 1
    release_frame: 848         # first frame at or after the release
    theta0: 1.583591           # rad (90.73 deg), resting angle
    trigger_accel: 19.827      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t08.csv
    experiment: 1
    load: 1                    # kg
    trial: 8
    release_time: 2.684559     # s after frame 1
    release_frame: 538         # first frame at or after the release
    theta0: 1.567790           # rad (89.83 deg), resting angle
    trigger_accel: 16.489      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t09.csv
    experiment: 1
    load: 1                    # kg
    trial: 9
    release_time: 1.992879     # s after frame 1
    release_frame: 400         # first frame at or after the release
    theta0: 1.581093           # rad (90.59 deg), resting angle
    trigger_accel: 23.376      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t10.csv
    experiment: 1
    load: 1                    # kg
    trial: 10
    release_time: 3.009506     # s after frame 1
    release_frame: 603         # first frame at or after the release
    theta0: 1.547395           # rad (88.66 deg), resting angle
    trigger_accel: 16.637      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_2kg_t11.csv
    experiment: 1
    load: 2                    # kg
    trial: 11
    release_time: 3.145436     # s after frame 1
    release_frame: 631         # first frame at or after the release
    theta0: 1.576388           # rad (90.32 deg), resting angle
    trigger_accel: 16.741      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_2kg_t12.csv
    experiment: 1
    load: 2                    # kg
    trial: 12
    release_time: 3.793979     # s after frame 1
    release_frame: 760         # first frame at or after the release
    theta0: 1.570735           # rad (90.00 deg), resting angle
    trigger_accel: 24.597      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_2kg_t13.csv
    experiment: 1
    load: 2                    # kg
    trial: 13
    release_time: 3.073407     # s after frame 1
    release_frame: 616         # first frame at or after the release
    theta0: 1.570159           # rad (89.96 deg), resting angle
    trigger_accel: 20.976      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t14.csv
    experiment: 1
    load: 0                    # kg
    trial: 14
    release_time: 1.050662     # s after frame 1
    release_frame: 212         # first frame at or after the release
    theta0: 1.555293           # rad (89.11 deg), resting angle
    trigger_accel: 16.416      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t15.csv
    experiment: 1
    load: 0                    # kg
    trial: 15
    release_time: 4.831522     # s after frame 1
    release_frame: 968         # first frame at or after the release
    theta0: 1.569454           # rad (89.92 deg), resting angle
    trigger_accel: 15.330      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t16.csv
    experiment: 1
    load: 0                    # kg
    trial: 16
    release_time: 4.242378     # s after frame 1
    release_frame: 850         # first frame at or after the release
    theta0: 1.556939           # rad (89.21 deg), resting angle
    trigger_accel: 20.559      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t01.csv
    experiment: 2
    load: 0                    # kg
    trial: 1
    release_time: 2.159981     # s after frame 1
    release_frame: 433         # first frame at or after the release
    theta0: 2.604751           # rad (149.24 deg), resting angle
    trigger_accel: 20.093      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t02.csv
    experiment: 2
    load: 0                    # kg
    trial: 2
    release_time: 2.220126     # s after frame 1
    release_frame: 446         # first frame at or after the release
    theta0: 2.609608           # rad (149.52 deg), resting angle
    trigger_accel: 15.621      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t03.csv
    experiment: 2
    load: 0                    # kg
    trial: 3
    release_time: 2.217596     # s after frame 1
    release_frame: 445         # first frame at or after the release
    theta0: 2.596343           # rad (148.76 deg), resting angle
    trigger_accel: 17.481      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t04.csv
    experiment: 2
    load: 0                    # kg
    trial: 4
    release_time: 4.682001     # s after frame 1
    release_frame: 938         # first frame at or after the release
    theta0: 2.600918           # rad (149.02 deg), resting angle
    trigger_accel: 17.803      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t05.csv
    experiment: 2
    load: 0                    # kg
    trial: 5
    release_time: 1.373749     # s after frame 1
    release_frame: 276         # first frame at or after the release
    theta0: 2.638619           # rad (151.18 deg), resting angle
    trigger_accel: 22.775      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t06.csv
    experiment: 2
    load: 1                    # kg
    trial: 6
    release_time: 2.587813     # s after frame 1
    release_frame: 519         # first frame at or after the release
    theta0: 2.628840           # rad (150.62 deg), resting angle
    trigger_accel: 16.122      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t07.csv
    experiment: 2
    load: 1                    # kg
    trial: 7
    release_time: 2.401687     # s after frame 1
    release_frame: 482         # first frame at or after the release
    theta0: 2.604820           # rad (149.25 deg), resting angle
    trigger_accel: 17.756      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t08.csv
    experiment: 2
    load: 1                    # kg
    trial: 8
    release_time: 1.016257     # s after frame 1
    release_frame: 205         # first frame at or after the release
    theta0: 2.590939           # rad (148.45 deg), resting angle
    trigger_accel: 24.158      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t09.csv
    experiment: 2
    load: 1                    # kg
    trial: 9
    release_time: 2.846643     # s after frame 1
    release_frame: 571         # first frame at or after the release
    theta0: 2.628198           # rad (150.58 deg), resting angle
    trigger_accel: 16.463      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t10.csv
    experiment: 2
    load: 1                    # kg
    trial: 10
    release_time: 3.150619     # s after frame 1
    release_frame: 632         # first frame at or after the release
    theta0: 2.627711           # rad (150.56 deg), resting angle
    trigger_accel: 24.001      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_2kg_t11.csv
    experiment: 2
    load: 2                    # kg
    trial: 11
    release_time: 4.176299     # s after frame 1
    release_frame: 837         # first frame at or after the release
    theta0: 2.619698           # rad (150.10 deg), resting angle
    trigger_accel: 16.731      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_2kg_t12.csv
    experiment: 2
    load: 2                    # kg
    trial: 12
    release_time: 4.784231     # s after frame 1
    release_frame: 958         # first frame at or after the release
    theta0: 2.579576           # rad (147.80 deg), resting angle
    trigger_accel: 23.742      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_2kg_t13.csv
    experiment: 2
    load: 2                    # kg
    trial: 13
    release_time: 4.517539     # s after frame 1
    release_frame: 905         # first frame at or after the release
    theta0: 2.624640           # rad (150.38 deg), resting angle
    trigger_accel: 15.657      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t14.csv
    experiment: 2
    load: 0                    # kg
    trial: 14
    release_time: 4.551088     # s after frame 1
    release_frame: 912         # first frame at or after the release
    theta0: 2.620075           # rad (150.12 deg), resting angle
    trigger_accel: 22.129      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t15.csv
    experiment: 2
    load: 0                    # kg
    trial: 15
    release_time: 3.893280     # s after frame 1
    release_frame: 780         # first frame at or after the release
    theta0: 2.631306           # rad (150.76 deg), resting angle
    trigger_accel: 20.774      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t16.csv
    experiment: 2
    load: 0                    # kg
    trial: 16
    release_time: 2.920248     # s after frame 1
    release_frame: 586         # first frame at or after the release
    theta0: 2.628414           # rad (150.60 deg), resting angle
    trigger_accel: 18.962      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t01.csv
    experiment: 3
    load: 0                    # kg
    trial: 1
    release_time: 3.378210     # s after frame 1
    release_frame: 677         # first frame at or after the release
    theta0: 0.770985           # rad (44.17 deg), resting angle
    trigger_accel: 20.625      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t02.csv
    experiment: 3
    load: 0                    # kg
    trial: 2
    release_time: 2.472087     # s after frame 1
    release_frame: 496         # first frame at or after the release
    theta0: 0.789023           # rad (45.21 deg), resting angle
    trigger_accel: 20.990      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t03.csv
    experiment: 3
    load: 0                    # kg
    trial: 3
    release_time: 3.243991     # s after frame 1
    release_frame: 650         # first frame at or after the release
    theta0: 0.801326           # rad (45.91 deg), resting angle
    trigger_accel: 19.976      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t04.csv
    experiment: 3
    load: 0                    # kg
    trial: 4
    release_time: 3.212219     # s after frame 1
    release_frame: 644         # first frame at or after the release
    theta0: 0.786820           # rad (45.08 deg), resting angle
    trigger_accel: 20.660      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t05.csv
    experiment: 3
    load: 0                    # kg
    trial: 5
    release_time: 3.318492     # s after frame 1
    release_frame: 665         # first frame at or after the release
    theta0: 0.790258           # rad (45.28 deg), resting angle
    trigger_accel: 19.838      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t06.csv
    experiment: 3
    load: 1                    # kg
    trial: 6
    release_time: 2.008030     # s after frame 1
    release_frame: 403         # first frame at or after the release
    theta0: 0.769982           # rad (44.12 deg), resting angle
    trigger_accel: 23.779      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t07.csv
    experiment: 3
    load: 1                    # kg
    trial: 7
    release_time: 1.801499     # s after frame 1
    release_frame: 362         # first frame at or after the release
    theta0: 0.776883           # rad (44.51 deg), resting angle
    trigger_accel: 22.076      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t08.csv
    experiment: 3
    load: 1                    # kg
    trial: 8
    release_time: 1.169949     # s after frame 1
    release_frame: 235         # first frame at or after the release
    theta0: 0.798376           # rad (45.74 deg), resting angle
    trigger_accel: 19.471      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t09.csv
    experiment: 3
    load: 1                    # kg
    trial: 9
    release_time: 2.650138     # s after frame 1
    release_frame: 532         # first frame at or after the release
    theta0: 0.809947           # rad (46.41 deg), resting angle
    trigger_accel: 18.313      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t10.csv
    experiment: 3
    load: 1                    # kg
    trial: 10
    release_time: 1.534843     # s after frame 1
    release_frame: 308         # first frame at or after the release
    theta0: 0.798219           # rad (45.73 deg), resting angle
    trigger_accel: 23.171      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_2kg_t11.csv
    experiment: 3
    load: 2                    # kg
    trial: 11
    release_time: 2.519203     # s after frame 1
    release_frame: 505         # first frame at or after the release
    theta0: 0.779248           # rad (44.65 deg), resting angle
    trigger_accel: 18.331      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_2kg_t12.csv
    experiment: 3
    load: 2                    # kg
    trial: 12
    release_time: 1.718316     # s after frame 1
    release_frame: 345         # first frame at or after the release
    theta0: 0.772276           # rad (44.25 deg), resting angle
    trigger_accel: 20.986      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_2kg_t13.csv
    experiment: 3
    load: 2                    # kg
    trial: 13
    release_time: 1.335997     # s after frame 1
    release_frame: 269         # first frame at or after the release
    theta0: 0.769704           # rad (44.10 deg), resting angle
    trigger_accel: 16.160      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t14.csv
    experiment: 3
    load: 0                    # kg
    trial: 14
    release_time: 2.394980     # s after frame 1
    release_frame: 480         # first frame at or after the release
    theta0: 0.764739           # rad (43.82 deg), resting angle
    trigger_accel: 16.300      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t15.csv
    experiment: 3
    load: 0                    # kg
    trial: 15
    release_time: 4.766723     # s after frame 1
    release_frame: 955         # first frame at or after the release
    theta0: 0.795185           # rad (45.56 deg), resting angle
    trigger_accel: 20.050      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t16.csv
    experiment: 3
    load: 0                    # kg
    trial: 16
    release_time: 0.634518     # s after frame 1
    release_frame: 128         # first frame at or after the release
    theta0: 0.766180           # rad (43.90 deg), resting angle
    trigger_accel: 19.019      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
