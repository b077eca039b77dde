# Manifest of a synthetic protocol written by armfit_synth: what each recording holds
# (release instant, resting angle, faults). Like the truth file it is the generator's
# hidden side: the fit must never read it.
synthetic: true
subject: P4
subject_file: "data/demo/none_P4.yaml"
truth_file: "data/demo/truth/none_P4.truth.yaml"
seed: 104
rate_hz: 200
frames: 2000        # per trial; frame k at (k - 1) / rate_hz
qc_window: 2      # s after the release: a gap here spoils the trial
format: angle      # t,theta files: 0.5 s of rest before the detected release, 2.5 s after
trials:
  - file: exp1_0kg_t01.csv
    experiment: 1
    load: 0                    # kg
    trial: 1
    release_time: 4.417493     # s after frame 1
    release_frame: 885         # first frame at or after the release
    theta0: 1.589326           # rad (91.06 deg), resting angle
    trigger_accel: 19.615      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t02.csv
    experiment: 1
    load: 0                    # kg
    trial: 2
    release_time: 2.355525     # s after frame 1
    release_frame: 473         # first frame at or after the release
    theta0: 1.556906           # rad (89.20 deg), resting angle
    trigger_accel: 19.357      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t03.csv
    experiment: 1
    load: 0                    # kg
    trial: 3
    release_time: 1.057137     # s after frame 1
    release_frame: 213         # first frame at or after the release
    theta0: 1.562429           # rad (89.52 deg), resting angle
    trigger_accel: 19.420      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t04.csv
    experiment: 1
    load: 0                    # kg
    trial: 4
    release_time: 4.874043     # s after frame 1
    release_frame: 976         # first frame at or after the release
    theta0: 1.552305           # rad (88.94 deg), resting angle
    trigger_accel: 18.858      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t05.csv
    experiment: 1
    load: 0                    # kg
    trial: 5
    release_time: 4.920566     # s after frame 1
    release_frame: 986         # first frame at or after the release
    theta0: 1.543840           # rad (88.46 deg), resting angle
    trigger_accel: 17.599      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t06.csv
    experiment: 1
    load: 1                    # kg
    trial: 6
    release_time: 2.911861     # s after frame 1
    release_frame: 584         # first frame at or after the release
    theta0: 1.557574           # rad (89.24 deg), resting angle
    trigger_accel: 15.547      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t07.csv
    experiment: 1
    load: 1                    # kg
    trial: 7
    release_time: 4.730494     # s after frame 1
    release_frame: 948         # first frame at or after the release
    theta0: 1.563202           # rad (89.56 deg), resting angle
    trigger_accel: 23.187      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t08.csv
    experiment: 1
    load: 1                    # kg
    trial: 8
    release_time: 1.684042     # s after frame 1
    release_frame: 338         # first frame at or after the release
    theta0: 1.577800           # rad (90.40 deg), resting angle
    trigger_accel: 22.038      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t09.csv
    experiment: 1
    load: 1                    # kg
    trial: 9
    release_time: 2.749600     # s after frame 1
    release_frame: 551         # first frame at or after the release
    theta0: 1.582812           # rad (90.69 deg), resting angle
    trigger_accel: 18.894      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t10.csv
    experiment: 1
    load: 1                    # kg
    trial: 10
    release_time: 4.290359     # s after frame 1
    release_frame: 860         # first frame at or after the release
    theta0: 1.575851           # rad (90.29 deg), resting angle
    trigger_accel: 22.091      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_2kg_t11.csv
    experiment: 1
    load: 2                    # kg
    trial: 11
    release_time: 2.218591     # s after frame 1
    release_frame: 445         # first frame at or after the release
    theta0: 1.573358           # rad (90.15 deg), resting angle
    trigger_accel: 21.986      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_2kg_t12.csv
    experiment: 1
    load: 2                    # kg
    trial: 12
    release_time: 3.210954     # s after frame 1
    release_frame: 644         # first frame at or after the release
    theta0: 1.601358           # rad (91.75 deg), resting angle
    trigger_accel: 18.002      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_2kg_t13.csv
    experiment: 1
    load: 2                    # kg
    trial: 13
    release_time: 1.968565     # s after frame 1
    release_frame: 395         # first frame at or after the release
    theta0: 1.589111           # rad (91.05 deg), resting angle
    trigger_accel: 15.872      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t14.csv
    experiment: 1
    load: 0                    # kg
    trial: 14
    release_time: 2.942416     # s after frame 1
    release_frame: 590         # first frame at or after the release
    theta0: 1.581731           # rad (90.63 deg), resting angle
    trigger_accel: 19.254      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t15.csv
    experiment: 1
    load: 0                    # kg
    trial: 15
    release_time: 4.048380     # s after frame 1
    release_frame: 811         # first frame at or after the release
    theta0: 1.571962           # rad (90.07 deg), resting angle
    trigger_accel: 21.525      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t16.csv
    experiment: 1
    load: 0                    # kg
    trial: 16
    release_time: 1.777706     # s after frame 1
    release_frame: 357         # first frame at or after the release
    theta0: 1.600859           # rad (91.72 deg), resting angle
    trigger_accel: 23.073      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t01.csv
    experiment: 2
    load: 0                    # kg
    trial: 1
    release_time: 1.860360     # s after frame 1
    release_frame: 374         # first frame at or after the release
    theta0: 2.599171           # rad (148.92 deg), resting angle
    trigger_accel: 16.775      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t02.csv
    experiment: 2
    load: 0                    # kg
    trial: 2
    release_time: 4.796559     # s after frame 1
    release_frame: 961         # first frame at or after the release
    theta0: 2.629705           # rad (150.67 deg), resting angle
    trigger_accel: 24.336      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t03.csv
    experiment: 2
    load: 0                    # kg
    trial: 3
    release_time: 1.335295     # s after frame 1
    release_frame: 269         # first frame at or after the release
    theta0: 2.610373           # rad (149.56 deg), resting angle
    trigger_accel: 20.194      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t04.csv
    experiment: 2
    load: 0                    # kg
    trial: 4
    release_time: 4.671761     # s after frame 1
    release_frame: 936         # first frame at or after the release
    theta0: 2.628748           # rad (150.62 deg), resting angle
    trigger_accel: 23.980      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t05.csv
    experiment: 2
    load: 0                    # kg
    trial: 5
    release_time: 0.988278     # s after frame 1
    release_frame: 199         # first frame at or after the release
    theta0: 2.637893           # rad (151.14 deg), resting angle
    trigger_accel: 16.512      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t06.csv
    experiment: 2
    load: 1                    # kg
    trial: 6
    release_time: 1.015329     # s after frame 1
    release_frame: 205         # first frame at or after the release
    theta0: 2.644870           # rad (151.54 deg), resting angle
    trigger_accel: 22.550      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t07.csv
    experiment: 2
    load: 1                    # kg
    trial: 7
    release_time: 1.397609     # s after frame 1
    release_frame: 281         # first frame at or after the release
    theta0: 2.625489           # rad (150.43 deg), resting angle
    trigger_accel: 15.749      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t08.csv
    experiment: 2
    load: 1                    # kg
    trial: 8
    release_time: 4.264255     # s after frame 1
    release_frame: 854         # first frame at or after the release
    theta0: 2.625277           # rad (150.42 deg), resting angle
    trigger_accel: 19.475      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t09.csv
    experiment: 2
    load: 1                    # kg
    trial: 9
    release_time: 0.602191     # s after frame 1
    release_frame: 122         # first frame at or after the release
    theta0: 2.609698           # rad (149.52 deg), resting angle
    trigger_accel: 20.468      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t10.csv
    experiment: 2
    load: 1                    # kg
    trial: 10
    release_time: 1.720307     # s after frame 1
    release_frame: 346         # first frame at or after the release
    theta0: 2.596229           # rad (148.75 deg), resting angle
    trigger_accel: 16.964      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_2kg_t11.csv
    experiment: 2
    load: 2                    # kg
    trial: 11
    release_time: 2.563935     # s after frame 1
    release_frame: 514         # first frame at or after the release
    theta0: 2.599143           # rad (148.92 deg), resting angle
    trigger_accel: 15.311      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_2kg_t12.csv
    experiment: 2
    load: 2                    # kg
    trial: 12
    release_time: 2.543780     # s after frame 1
    release_frame: 510         # first frame at or after the release
    theta0: 2.623106           # rad (150.29 deg), resting angle
    trigger_accel: 15.727      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_2kg_t13.csv
    experiment: 2
    load: 2                    # kg
    trial: 13
    release_time: 1.933343     # s after frame 1
    release_frame: 388         # first frame at or after the release
    theta0: 2.632920           # rad (150.86 deg), resting angle
    trigger_accel: 18.160      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t14.csv
    experiment: 2
    load: 0                    # kg
    trial: 14
    release_time: 1.774071     # s after frame 1
    release_frame: 356         # first frame at or after the release
    theta0: 2.619683           # rad (150.10 deg), resting angle
    trigger_accel: 18.424      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t15.csv
    experiment: 2
    load: 0                    # kg
    trial: 15
    release_time: 2.415016     # s after frame 1
    release_frame: 485         # first frame at or after the release
    theta0: 2.604715           # rad (149.24 deg), resting angle
    trigger_accel: 22.114      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t16.csv
    experiment: 2
    load: 0                    # kg
    trial: 16
    release_time: 3.740391     # s after frame 1
    release_frame: 750         # first frame at or after the release
    theta0: 2.627311           # rad (150.53 deg), resting angle
    trigger_accel: 15.957      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t01.csv
    experiment: 3
    load: 0                    # kg
    trial: 1
    release_time: 0.539514     # s after frame 1
    release_frame: 109         # first frame at or after the release
    theta0: 0.805883           # rad (46.17 deg), resting angle
    trigger_accel: 22.728      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t02.csv
    experiment: 3
    load: 0                    # kg
    trial: 2
    release_time: 4.172352     # s after frame 1
    release_frame: 836         # first frame at or after the release
    theta0: 0.756195           # rad (43.33 deg), resting angle
    trigger_accel: 18.058      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t03.csv
    experiment: 3
    load: 0                    # kg
    trial: 3
    release_time: 2.892795     # s after frame 1
    release_frame: 580         # first frame at or after the release
    theta0: 0.775053           # rad (44.41 deg), resting angle
    trigger_accel: 15.854      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t04.csv
    experiment: 3
    load: 0                    # kg
    trial: 4
    release_time: 4.350424     # s after frame 1
    release_frame: 872         # first frame at or after the release
    theta0: 0.773926           # rad (44.34 deg), resting angle
    trigger_accel: 15.466      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t05.csv
    experiment: 3
    load: 0                    # kg
    trial: 5
    release_time: 0.815039     # s after frame 1
    release_frame: 165         # first frame at or after the release
    theta0: 0.792040           # rad (45.38 deg), resting angle
    trigger_accel: 22.365      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t06.csv
    experiment: 3
    load: 1                    # kg
    trial: 6
    release_time: 2.193870     # s after frame 1
    release_frame: 440         # first frame at or after the release
    theta0: 0.792307           # rad (45.40 deg), resting angle
    trigger_accel: 19.661      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t07.csv
    experiment: 3
    load: 1                    # kg
    trial: 7
    release_time: 0.543948     # s after frame 1
    release_frame: 110         # first frame at or after the release
    theta0: 0.780415           # rad (44.71 deg), resting angle
    trigger_accel: 16.599      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t08.csv
    experiment: 3
    load: 1                    # kg
    trial: 8
    release_time: 3.371428     # s after frame 1
    release_frame: 676         # first frame at or after the release
    theta0: 0.826186           # rad (47.34 deg), resting angle
    trigger_accel: 17.366      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t09.csv
    experiment: 3
    load: 1                    # kg
    trial: 9
    release_time: 3.209401     # s after frame 1
    release_frame: 643         # first frame at or after the release
    theta0: 0.772337           # rad (44.25 deg), resting angle
    trigger_accel: 24.631      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t10.csv
    experiment: 3
    load: 1                    # kg
    trial: 10
    release_time: 3.368298     # s after frame 1
    release_frame: 675         # first frame at or after the release
    theta0: 0.758218           # rad (43.44 deg), resting angle
    trigger_accel: 18.900      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_2kg_t11.csv
    experiment: 3
    load: 2                    # kg
    trial: 11
    release_time: 3.581181     # s after frame 1
    release_frame: 718         # first frame at or after the release
    theta0: 0.792511           # rad (45.41 deg), resting angle
    trigger_accel: 18.137      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_2kg_t12.csv
    experiment: 3
    load: 2                    # kg
    trial: 12
    release_time: 3.385229     # s after frame 1
    release_frame: 679         # first frame at or after the release
    theta0: 0.813270           # rad (46.60 deg), resting angle
    trigger_accel: 22.394      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_2kg_t13.csv
    experiment: 3
    load: 2                    # kg
    trial: 13
    release_time: 3.477083     # s after frame 1
    release_frame: 697         # first frame at or after the release
    theta0: 0.766494           # rad (43.92 deg), resting angle
    trigger_accel: 19.768      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t14.csv
    experiment: 3
    load: 0                    # kg
    trial: 14
    release_time: 1.158035     # s after frame 1
    release_frame: 233         # first frame at or after the release
    theta0: 0.778079           # rad (44.58 deg), resting angle
    trigger_accel: 19.960      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t15.csv
    experiment: 3
    load: 0                    # kg
    trial: 15
    release_time: 1.451160     # s after frame 1
    release_frame: 292         # first frame at or after the release
    theta0: 0.803501           # rad (46.04 deg), resting angle
    trigger_accel: 22.314      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t16.csv
    experiment: 3
    load: 0                    # kg
    trial: 16
    release_time: 1.053457     # s after frame 1
    release_frame: 212         # first frame at or after the release
    theta0: 0.757491           # rad (43.40 deg), resting angle
    trigger_accel: 22.229      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
