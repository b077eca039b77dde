# Manifest of a synthetic protocol written by armfit_synth: what each recording holds
# (release instant, resting angle, faults). Like the truth file it is the generator's
# hidden side: the fit must never read it.
synthetic: true
subject: P2
subject_file: "data/demo/none_P2.yaml"
truth_file: "data/demo/truth/none_P2.truth.yaml"
seed: 102
rate_hz: 200
frames: 2000        # per trial; frame k at (k - 1) / rate_hz
qc_window: 2      # s after the release: a gap here spoils the trial
format: angle      # t,theta files: 0.5 s of rest before the detected release, 2.5 s after
trials:
  - file: exp1_0kg_t01.csv
    experiment: 1
    load: 0                    # kg
    trial: 1
    release_time: 4.960832     # s after frame 1
    release_frame: 994         # first frame at or after the release
    theta0: 1.564865           # rad (89.66 deg), resting angle
    trigger_accel: 21.556      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t02.csv
    experiment: 1
    load: 0                    # kg
    trial: 2
    release_time: 1.031053     # s after frame 1
    release_frame: 208         # first frame at or after the release
    theta0: 1.567490           # rad (89.81 deg), resting angle
    trigger_accel: 23.976      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t03.csv
    experiment: 1
    load: 0                    # kg
    trial: 3
    release_time: 2.846408     # s after frame 1
    release_frame: 571         # first frame at or after the release
    theta0: 1.543786           # rad (88.45 deg), resting angle
    trigger_accel: 19.014      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t04.csv
    experiment: 1
    load: 0                    # kg
    trial: 4
    release_time: 3.963276     # s after frame 1
    release_frame: 794         # first frame at or after the release
    theta0: 1.587449           # rad (90.95 deg), resting angle
    trigger_accel: 19.239      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t05.csv
    experiment: 1
    load: 0                    # kg
    trial: 5
    release_time: 4.640533     # s after frame 1
    release_frame: 930         # first frame at or after the release
    theta0: 1.542294           # rad (88.37 deg), resting angle
    trigger_accel: 18.974      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t06.csv
    experiment: 1
    load: 1                    # kg
    trial: 6
    release_time: 1.080506     # s after frame 1
    release_frame: 218         # first frame at or after the release
    theta0: 1.569690           # rad (89.94 deg), resting angle
    trigger_accel: 17.569      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t07.csv
    experiment: 1
    load: 1                    # kg
    trial: 7
    release_time: 3.806970     # s after frame 1
    release_frame: 763         # first frame at or after the release
    theta0: 1.577070           # rad (90.36 deg), resting angle
    trigger_accel: 15.651      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t08.csv
    experiment: 1
    load: 1                    # kg
    trial: 8
    release_time: 1.665640     # s after frame 1
    release_frame: 335         # first frame at or after the release
    theta0: 1.537488           # rad (88.09 deg), resting angle
    trigger_accel: 15.404      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t09.csv
    experiment: 1
    load: 1                    # kg
    trial: 9
    release_time: 0.511096     # s after frame 1
    release_frame: 104         # first frame at or after the release
    theta0: 1.586169           # rad (90.88 deg), resting angle
    trigger_accel: 23.202      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t10.csv
    experiment: 1
    load: 1                    # kg
    trial: 10
    release_time: 2.661163     # s after frame 1
    release_frame: 534         # first frame at or after the release
    theta0: 1.563372           # rad (89.57 deg), resting angle
    trigger_accel: 17.551      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_2kg_t11.csv
    experiment: 1
    load: 2                    # kg
    trial: 11
    release_time: 4.847183     # s after frame 1
    release_frame: 971         # first frame at or after the release
    theta0: 1.547271           # rad (88.65 deg), resting angle
    trigger_accel: 15.223      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_2kg_t12.csv
    experiment: 1
    load: 2                    # kg
    trial: 12
    release_time: 1.064220     # s after frame 1
    release_frame: 214         # first frame at or after the release
    theta0: 1.576673           # rad (90.34 deg), resting angle
    trigger_accel: 15.371      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_2kg_t13.csv
    experiment: 1
    load: 2                    # kg
    trial: 13
    release_time: 3.826229     # s after frame 1
    release_frame: 767         # first frame at or after the release
    theta0: 1.581664           # rad (90.62 deg), resting angle
    trigger_accel: 19.327      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t14.csv
    experiment: 1
    load: 0                    # kg
    trial: 14
    release_time: 4.038267     # s after frame 1
    release_frame: 809         # first frame at or after the release
    theta0: 1.578999           # rad (90.47 deg), resting angle
    trigger_accel: 23.936      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t15.csv
    experiment: 1
    load: 0                    # kg
    trial: 15
    release_time: 4.682045     # s after frame 1
    release_frame: 938         # first frame at or after the release
    theta0: 1.612871           # rad (92.41 deg), resting angle
    trigger_accel: 19.142      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t16.csv
    experiment: 1
    load: 0                    # kg
    trial: 16
    release_time: 4.381768     # s after frame 1
    release_frame: 878         # first frame at or after the release
    theta0: 1.568262           # rad (89.85 deg), resting angle
    trigger_accel: 17.953      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t01.csv
    experiment: 2
    load: 0                    # kg
    trial: 1
    release_time: 3.001376     # s after frame 1
    release_frame: 602         # first frame at or after the release
    theta0: 2.657278           # rad (152.25 deg), resting angle
    trigger_accel: 19.381      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t02.csv
    experiment: 2
    load: 0                    # kg
    trial: 2
    release_time: 3.807501     # s after frame 1
    release_frame: 763         # first frame at or after the release
    theta0: 2.630756           # rad (150.73 deg), resting angle
    trigger_accel: 18.015      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t03.csv
    experiment: 2
    load: 0                    # kg
    trial: 3
    release_time: 2.680464     # s after frame 1
    release_frame: 538         # first frame at or after the release
    theta0: 2.609358           # rad (149.51 deg), resting angle
    trigger_accel: 16.147      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t04.csv
    experiment: 2
    load: 0                    # kg
    trial: 4
    release_time: 4.709074     # s after frame 1
    release_frame: 943         # first frame at or after the release
    theta0: 2.623984           # rad (150.34 deg), resting angle
    trigger_accel: 21.188      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t05.csv
    experiment: 2
    load: 0                    # kg
    trial: 5
    release_time: 1.788962     # s after frame 1
    release_frame: 359         # first frame at or after the release
    theta0: 2.634667           # rad (150.96 deg), resting angle
    trigger_accel: 23.209      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t06.csv
    experiment: 2
    load: 1                    # kg
    trial: 6
    release_time: 2.294492     # s after frame 1
    release_frame: 460         # first frame at or after the release
    theta0: 2.611075           # rad (149.60 deg), resting angle
    trigger_accel: 21.815      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t07.csv
    experiment: 2
    load: 1                    # kg
    trial: 7
    release_time: 4.613596     # s after frame 1
    release_frame: 924         # first frame at or after the release
    theta0: 2.588600           # rad (148.32 deg), resting angle
    trigger_accel: 20.706      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t08.csv
    experiment: 2
    load: 1                    # kg
    trial: 8
    release_time: 1.173398     # s after frame 1
    release_frame: 236         # first frame at or after the release
    theta0: 2.595896           # rad (148.73 deg), resting angle
    trigger_accel: 22.598      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t09.csv
    experiment: 2
    load: 1                    # kg
    trial: 9
    release_time: 2.373721     # s after frame 1
    release_frame: 476         # first frame at or after the release
    theta0: 2.619682           # rad (150.10 deg), resting angle
    trigger_accel: 15.997      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t10.csv
    experiment: 2
    load: 1                    # kg
    trial: 10
    release_time: 1.170379     # s after frame 1
    release_frame: 236         # first frame at or after the release
    theta0: 2.583082           # rad (148.00 deg), resting angle
    trigger_accel: 24.461      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_2kg_t11.csv
    experiment: 2
    load: 2                    # kg
    trial: 11
    release_time: 4.623946     # s after frame 1
    release_frame: 926         # first frame at or after the release
    theta0: 2.615648           # rad (149.87 deg), resting angle
    trigger_accel: 18.609      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_2kg_t12.csv
    experiment: 2
    load: 2                    # kg
    trial: 12
    release_time: 3.271455     # s after frame 1
    release_frame: 656         # first frame at or after the release
    theta0: 2.585778           # rad (148.15 deg), resting angle
    trigger_accel: 19.924      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_2kg_t13.csv
    experiment: 2
    load: 2                    # kg
    trial: 13
    release_time: 3.452528     # s after frame 1
    release_frame: 692         # first frame at or after the release
    theta0: 2.619501           # rad (150.09 deg), resting angle
    trigger_accel: 20.353      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t14.csv
    experiment: 2
    load: 0                    # kg
    trial: 14
    release_time: 0.871580     # s after frame 1
    release_frame: 176         # first frame at or after the release
    theta0: 2.634466           # rad (150.94 deg), resting angle
    trigger_accel: 15.898      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t15.csv
    experiment: 2
    load: 0                    # kg
    trial: 15
    release_time: 2.148413     # s after frame 1
    release_frame: 431         # first frame at or after the release
    theta0: 2.614493           # rad (149.80 deg), resting angle
    trigger_accel: 24.951      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t16.csv
    experiment: 2
    load: 0                    # kg
    trial: 16
    release_time: 1.613553     # s after frame 1
    release_frame: 324         # first frame at or after the release
    theta0: 2.620696           # rad (150.15 deg), resting angle
    trigger_accel: 22.800      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t01.csv
    experiment: 3
    load: 0                    # kg
    trial: 1
    release_time: 0.542380     # s after frame 1
    release_frame: 110         # first frame at or after the release
    theta0: 0.755799           # rad (43.30 deg), resting angle
    trigger_accel: 19.685      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t02.csv
    experiment: 3
    load: 0                    # kg
    trial: 2
    release_time: 4.161208     # s after frame 1
    release_frame: 834         # first frame at or after the release
    theta0: 0.766256           # rad (43.90 deg), resting angle
    trigger_accel: 15.974      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t03.csv
    experiment: 3
    load: 0                    # kg
    trial: 3
    release_time: 1.991700     # s after frame 1
    release_frame: 400         # first frame at or after the release
    theta0: 0.803405           # rad (46.03 deg), resting angle
    trigger_accel: 22.220      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t04.csv
    experiment: 3
    load: 0                    # kg
    trial: 4
    release_time: 2.359548     # s after frame 1
    release_frame: 473         # first frame at or after the release
    theta0: 0.792902           # rad (45.43 deg), resting angle
    trigger_accel: 21.081      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t05.csv
    experiment: 3
    load: 0                    # kg
    trial: 5
    release_time: 3.740054     # s after frame 1
    release_frame: 750         # first frame at or after the release
    theta0: 0.756070           # rad (43.32 deg), resting angle
    trigger_accel: 20.566      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t06.csv
    experiment: 3
    load: 1                    # kg
    trial: 6
    release_time: 3.485405     # s after frame 1
    release_frame: 699         # first frame at or after the release
    theta0: 0.791897           # rad (45.37 deg), resting angle
    trigger_accel: 19.702      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t07.csv
    experiment: 3
    load: 1                    # kg
    trial: 7
    release_time: 2.989788     # s after frame 1
    release_frame: 599         # first frame at or after the release
    theta0: 0.769430           # rad (44.09 deg), resting angle
    trigger_accel: 19.003      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t08.csv
    experiment: 3
    load: 1                    # kg
    trial: 8
    release_time: 0.739880     # s after frame 1
    release_frame: 149         # first frame at or after the release
    theta0: 0.775973           # rad (44.46 deg), resting angle
    trigger_accel: 17.296      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t09.csv
    experiment: 3
    load: 1                    # kg
    trial: 9
    release_time: 3.550921     # s after frame 1
    release_frame: 712         # first frame at or after the release
    theta0: 0.814566           # rad (46.67 deg), resting angle
    trigger_accel: 23.238      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t10.csv
    experiment: 3
    load: 1                    # kg
    trial: 10
    release_time: 2.634629     # s after frame 1
    release_frame: 528         # first frame at or after the release
    theta0: 0.785480           # rad (45.00 deg), resting angle
    trigger_accel: 24.957      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_2kg_t11.csv
    experiment: 3
    load: 2                    # kg
    trial: 11
    release_time: 4.226548     # s after frame 1
    release_frame: 847         # first frame at or after the release
    theta0: 0.801422           # rad (45.92 deg), resting angle
    trigger_accel: 15.443      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_2kg_t12.csv
    experiment: 3
    load: 2                    # kg
    trial: 12
    release_time: 1.321826     # s after frame 1
    release_frame: 266         # first frame at or after the release
    theta0: 0.762632           # rad (43.70 deg), resting angle
    trigger_accel: 22.408      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_2kg_t13.csv
    experiment: 3
    load: 2                    # kg
    trial: 13
    release_time: 0.555276     # s after frame 1
    release_frame: 113         # first frame at or after the release
    theta0: 0.762518           # rad (43.69 deg), resting angle
    trigger_accel: 23.224      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t14.csv
    experiment: 3
    load: 0                    # kg
    trial: 14
    release_time: 4.062851     # s after frame 1
    release_frame: 814         # first frame at or after the release
    theta0: 0.782533           # rad (44.84 deg), resting angle
    trigger_accel: 17.581      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t15.csv
    experiment: 3
    load: 0                    # kg
    trial: 15
    release_time: 3.795586     # s after frame 1
    release_frame: 761         # first frame at or after the release
    theta0: 0.808156           # rad (46.30 deg), resting angle
    trigger_accel: 23.617      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t16.csv
    experiment: 3
    load: 0                    # kg
    trial: 16
    release_time: 2.746875     # s after frame 1
    release_frame: 551         # first frame at or after the release
    theta0: 0.784982           # rad (44.98 deg), resting angle
    trigger_accel: 20.635      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
