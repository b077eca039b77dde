# Manifest of a synthetic protocol written by armfit_synth: what each recording holds
# (release instant, resting angle, faults). Like the truth file it is the generator's
# hidden side: the fit must never read it.
synthetic: true
subject: P1
subject_file: "data/demo/stretch_reflex.yaml"
truth_file: "data/demo/truth/stretch_reflex.truth.yaml"
seed: 106
rate_hz: 200
frames: 2000        # per trial; frame k at (k - 1) / rate_hz
qc_window: 2      # s after the release: a gap here spoils the trial
format: angle      # t,theta files: 0.5 s of rest before the detected release, 2.5 s after
effects: [stretch_reflex]  # hidden, see the truth file
trials:
  - file: exp1_0kg_t01.csv
    experiment: 1
    load: 0                    # kg
    trial: 1
    release_time: 2.544204     # s after frame 1
    release_frame: 510         # first frame at or after the release
    theta0: 1.591098           # rad (91.16 deg), resting angle
    trigger_accel: 18.987      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t02.csv
    experiment: 1
    load: 0                    # kg
    trial: 2
    release_time: 3.508106     # s after frame 1
    release_frame: 703         # first frame at or after the release
    theta0: 1.610033           # rad (92.25 deg), resting angle
    trigger_accel: 19.120      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t03.csv
    experiment: 1
    load: 0                    # kg
    trial: 3
    release_time: 3.069052     # s after frame 1
    release_frame: 615         # first frame at or after the release
    theta0: 1.550915           # rad (88.86 deg), resting angle
    trigger_accel: 15.584      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t04.csv
    experiment: 1
    load: 0                    # kg
    trial: 4
    release_time: 2.833853     # s after frame 1
    release_frame: 568         # first frame at or after the release
    theta0: 1.570970           # rad (90.01 deg), resting angle
    trigger_accel: 21.336      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t05.csv
    experiment: 1
    load: 0                    # kg
    trial: 5
    release_time: 2.874867     # s after frame 1
    release_frame: 576         # first frame at or after the release
    theta0: 1.577420           # rad (90.38 deg), resting angle
    trigger_accel: 23.799      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t06.csv
    experiment: 1
    load: 1                    # kg
    trial: 6
    release_time: 3.833702     # s after frame 1
    release_frame: 768         # first frame at or after the release
    theta0: 1.565095           # rad (89.67 deg), resting angle
    trigger_accel: 21.302      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t07.csv
    experiment: 1
    load: 1                    # kg
    trial: 7
    release_time: 1.247255     # s after frame 1
    release_frame: 251         # first frame at or after the release
    theta0: 1.570048           # rad (89.96 deg), resting angle
    trigger_accel: 24.834      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t08.csv
    experiment: 1
    load: 1                    # kg
    trial: 8
    release_time: 4.911001     # s after frame 1
    release_frame: 984         # first frame at or after the release
    theta0: 1.576107           # rad (90.30 deg), resting angle
    trigger_accel: 15.200      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t09.csv
    experiment: 1
    load: 1                    # kg
    trial: 9
    release_time: 2.090594     # s after frame 1
    release_frame: 420         # first frame at or after the release
    theta0: 1.567559           # rad (89.81 deg), resting angle
    trigger_accel: 24.901      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t10.csv
    experiment: 1
    load: 1                    # kg
    trial: 10
    release_time: 2.661157     # s after frame 1
    release_frame: 534         # first frame at or after the release
    theta0: 1.568808           # rad (89.89 deg), resting angle
    trigger_accel: 17.084      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_2kg_t11.csv
    experiment: 1
    load: 2                    # kg
    trial: 11
    release_time: 0.726579     # s after frame 1
    release_frame: 147         # first frame at or after the release
    theta0: 1.572684           # rad (90.11 deg), resting angle
    trigger_accel: 15.783      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_2kg_t12.csv
    experiment: 1
    load: 2                    # kg
    trial: 12
    release_time: 0.618680     # s after frame 1
    release_frame: 125         # first frame at or after the release
    theta0: 1.539968           # rad (88.23 deg), resting angle
    trigger_accel: 21.216      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_2kg_t13.csv
    experiment: 1
    load: 2                    # kg
    trial: 13
    release_time: 2.412683     # s after frame 1
    release_frame: 484         # first frame at or after the release
    theta0: 1.587641           # rad (90.97 deg), resting angle
    trigger_accel: 17.666      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t14.csv
    experiment: 1
    load: 0                    # kg
    trial: 14
    release_time: 2.208124     # s after frame 1
    release_frame: 443         # first frame at or after the release
    theta0: 1.547805           # rad (88.68 deg), resting angle
    trigger_accel: 21.008      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t15.csv
    experiment: 1
    load: 0                    # kg
    trial: 15
    release_time: 2.331960     # s after frame 1
    release_frame: 468         # first frame at or after the release
    theta0: 1.576481           # rad (90.33 deg), resting angle
    trigger_accel: 23.468      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t16.csv
    experiment: 1
    load: 0                    # kg
    trial: 16
    release_time: 3.518515     # s after frame 1
    release_frame: 705         # first frame at or after the release
    theta0: 1.585698           # rad (90.85 deg), resting angle
    trigger_accel: 17.959      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t01.csv
    experiment: 2
    load: 0                    # kg
    trial: 1
    release_time: 3.198422     # s after frame 1
    release_frame: 641         # first frame at or after the release
    theta0: 2.585722           # rad (148.15 deg), resting angle
    trigger_accel: 15.735      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t02.csv
    experiment: 2
    load: 0                    # kg
    trial: 2
    release_time: 4.274823     # s after frame 1
    release_frame: 856         # first frame at or after the release
    theta0: 2.586148           # rad (148.18 deg), resting angle
    trigger_accel: 20.839      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t03.csv
    experiment: 2
    load: 0                    # kg
    trial: 3
    release_time: 1.620261     # s after frame 1
    release_frame: 326         # first frame at or after the release
    theta0: 2.622783           # rad (150.27 deg), resting angle
    trigger_accel: 20.443      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t04.csv
    experiment: 2
    load: 0                    # kg
    trial: 4
    release_time: 3.847066     # s after frame 1
    release_frame: 771         # first frame at or after the release
    theta0: 2.597267           # rad (148.81 deg), resting angle
    trigger_accel: 24.851      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t05.csv
    experiment: 2
    load: 0                    # kg
    trial: 5
    release_time: 1.984102     # s after frame 1
    release_frame: 398         # first frame at or after the release
    theta0: 2.634235           # rad (150.93 deg), resting angle
    trigger_accel: 15.478      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t06.csv
    experiment: 2
    load: 1                    # kg
    trial: 6
    release_time: 3.916169     # s after frame 1
    release_frame: 785         # first frame at or after the release
    theta0: 2.636710           # rad (151.07 deg), resting angle
    trigger_accel: 23.885      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t07.csv
    experiment: 2
    load: 1                    # kg
    trial: 7
    release_time: 1.118712     # s after frame 1
    release_frame: 225         # first frame at or after the release
    theta0: 2.611722           # rad (149.64 deg), resting angle
    trigger_accel: 20.194      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t08.csv
    experiment: 2
    load: 1                    # kg
    trial: 8
    release_time: 2.948181     # s after frame 1
    release_frame: 591         # first frame at or after the release
    theta0: 2.598085           # rad (148.86 deg), resting angle
    trigger_accel: 19.373      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t09.csv
    experiment: 2
    load: 1                    # kg
    trial: 9
    release_time: 3.476878     # s after frame 1
    release_frame: 697         # first frame at or after the release
    theta0: 2.637458           # rad (151.12 deg), resting angle
    trigger_accel: 20.886      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t10.csv
    experiment: 2
    load: 1                    # kg
    trial: 10
    release_time: 3.612442     # s after frame 1
    release_frame: 724         # first frame at or after the release
    theta0: 2.617370           # rad (149.96 deg), resting angle
    trigger_accel: 16.305      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_2kg_t11.csv
    experiment: 2
    load: 2                    # kg
    trial: 11
    release_time: 0.509381     # s after frame 1
    release_frame: 103         # first frame at or after the release
    theta0: 2.581493           # rad (147.91 deg), resting angle
    trigger_accel: 23.257      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_2kg_t12.csv
    experiment: 2
    load: 2                    # kg
    trial: 12
    release_time: 0.896959     # s after frame 1
    release_frame: 181         # first frame at or after the release
    theta0: 2.604266           # rad (149.21 deg), resting angle
    trigger_accel: 18.073      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_2kg_t13.csv
    experiment: 2
    load: 2                    # kg
    trial: 13
    release_time: 1.650573     # s after frame 1
    release_frame: 332         # first frame at or after the release
    theta0: 2.609760           # rad (149.53 deg), resting angle
    trigger_accel: 15.253      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t14.csv
    experiment: 2
    load: 0                    # kg
    trial: 14
    release_time: 3.262664     # s after frame 1
    release_frame: 654         # first frame at or after the release
    theta0: 2.643005           # rad (151.43 deg), resting angle
    trigger_accel: 20.472      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t15.csv
    experiment: 2
    load: 0                    # kg
    trial: 15
    release_time: 3.959477     # s after frame 1
    release_frame: 793         # first frame at or after the release
    theta0: 2.626695           # rad (150.50 deg), resting angle
    trigger_accel: 16.103      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t16.csv
    experiment: 2
    load: 0                    # kg
    trial: 16
    release_time: 3.236349     # s after frame 1
    release_frame: 649         # first frame at or after the release
    theta0: 2.611925           # rad (149.65 deg), resting angle
    trigger_accel: 21.117      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t01.csv
    experiment: 3
    load: 0                    # kg
    trial: 1
    release_time: 2.673441     # s after frame 1
    release_frame: 536         # first frame at or after the release
    theta0: 0.784520           # rad (44.95 deg), resting angle
    trigger_accel: 18.438      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t02.csv
    experiment: 3
    load: 0                    # kg
    trial: 2
    release_time: 1.962889     # s after frame 1
    release_frame: 394         # first frame at or after the release
    theta0: 0.784684           # rad (44.96 deg), resting angle
    trigger_accel: 21.826      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t03.csv
    experiment: 3
    load: 0                    # kg
    trial: 3
    release_time: 1.035131     # s after frame 1
    release_frame: 209         # first frame at or after the release
    theta0: 0.794039           # rad (45.50 deg), resting angle
    trigger_accel: 16.408      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t04.csv
    experiment: 3
    load: 0                    # kg
    trial: 4
    release_time: 3.391422     # s after frame 1
    release_frame: 680         # first frame at or after the release
    theta0: 0.779817           # rad (44.68 deg), resting angle
    trigger_accel: 24.866      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t05.csv
    experiment: 3
    load: 0                    # kg
    trial: 5
    release_time: 0.529102     # s after frame 1
    release_frame: 107         # first frame at or after the release
    theta0: 0.797202           # rad (45.68 deg), resting angle
    trigger_accel: 17.701      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t06.csv
    experiment: 3
    load: 1                    # kg
    trial: 6
    release_time: 3.637592     # s after frame 1
    release_frame: 729         # first frame at or after the release
    theta0: 0.800802           # rad (45.88 deg), resting angle
    trigger_accel: 19.872      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t07.csv
    experiment: 3
    load: 1                    # kg
    trial: 7
    release_time: 2.297632     # s after frame 1
    release_frame: 461         # first frame at or after the release
    theta0: 0.764784           # rad (43.82 deg), resting angle
    trigger_accel: 23.697      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t08.csv
    experiment: 3
    load: 1                    # kg
    trial: 8
    release_time: 4.533267     # s after frame 1
    release_frame: 908         # first frame at or after the release
    theta0: 0.803334           # rad (46.03 deg), resting angle
    trigger_accel: 18.909      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t09.csv
    experiment: 3
    load: 1                    # kg
    trial: 9
    release_time: 4.136885     # s after frame 1
    release_frame: 829         # first frame at or after the release
    theta0: 0.803115           # rad (46.02 deg), resting angle
    trigger_accel: 15.770      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t10.csv
    experiment: 3
    load: 1                    # kg
    trial: 10
    release_time: 2.011777     # s after frame 1
    release_frame: 404         # first frame at or after the release
    theta0: 0.763451           # rad (43.74 deg), resting angle
    trigger_accel: 21.501      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_2kg_t11.csv
    experiment: 3
    load: 2                    # kg
    trial: 11
    release_time: 4.188195     # s after frame 1
    release_frame: 839         # first frame at or after the release
    theta0: 0.805289           # rad (46.14 deg), resting angle
    trigger_accel: 19.537      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_2kg_t12.csv
    experiment: 3
    load: 2                    # kg
    trial: 12
    release_time: 2.249609     # s after frame 1
    release_frame: 451         # first frame at or after the release
    theta0: 0.789643           # rad (45.24 deg), resting angle
    trigger_accel: 24.226      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_2kg_t13.csv
    experiment: 3
    load: 2                    # kg
    trial: 13
    release_time: 3.107391     # s after frame 1
    release_frame: 623         # first frame at or after the release
    theta0: 0.807290           # rad (46.25 deg), resting angle
    trigger_accel: 24.682      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t14.csv
    experiment: 3
    load: 0                    # kg
    trial: 14
    release_time: 3.633496     # s after frame 1
    release_frame: 728         # first frame at or after the release
    theta0: 0.817743           # rad (46.85 deg), resting angle
    trigger_accel: 24.203      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t15.csv
    experiment: 3
    load: 0                    # kg
    trial: 15
    release_time: 2.860355     # s after frame 1
    release_frame: 574         # first frame at or after the release
    theta0: 0.755597           # rad (43.29 deg), resting angle
    trigger_accel: 22.979      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t16.csv
    experiment: 3
    load: 0                    # kg
    trial: 16
    release_time: 1.727868     # s after frame 1
    release_frame: 347         # first frame at or after the release
    theta0: 0.795259           # rad (45.56 deg), resting angle
    trigger_accel: 17.032      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
