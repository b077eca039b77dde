# Manifest of a synthetic protocol written by armfit_synth: what each recording holds
# (release instant, resting angle, faults). Like the truth file it is the generator's
# hidden side: the fit must never read it.
synthetic: true
subject: P1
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
    release_time: 1.040297     # s after frame 1
    release_frame: 210         # first frame at or after the release
    theta0: 1.547304           # rad (88.65 deg), resting angle
    trigger_accel: 24.214      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t02.csv
    experiment: 1
    load: 0                    # kg
    trial: 2
    release_time: 2.912446     # s after frame 1
    release_frame: 584         # first frame at or after the release
    theta0: 1.571547           # rad (90.04 deg), resting angle
    trigger_accel: 22.935      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t03.csv
    experiment: 1
    load: 0                    # kg
    trial: 3
    release_time: 0.696600     # s after frame 1
    release_frame: 141         # first frame at or after the release
    theta0: 1.574090           # rad (90.19 deg), resting angle
    trigger_accel: 22.609      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t04.csv
    experiment: 1
    load: 0                    # kg
    trial: 4
    release_time: 2.581205     # s after frame 1
    release_frame: 518         # first frame at or after the release
    theta0: 1.568077           # rad (89.84 deg), resting angle
    trigger_accel: 24.205      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t05.csv
    experiment: 1
    load: 0                    # kg
    trial: 5
    release_time: 3.279353     # s after frame 1
    release_frame: 657         # first frame at or after the release
    theta0: 1.551070           # rad (88.87 deg), resting angle
    trigger_accel: 17.708      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t06.csv
    experiment: 1
    load: 1                    # kg
    trial: 6
    release_time: 4.299015     # s after frame 1
    release_frame: 861         # first frame at or after the release
    theta0: 1.572946           # rad (90.12 deg), resting angle
    trigger_accel: 24.275      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t07.csv
    experiment: 1
    load: 1                    # kg
    trial: 7
    release_time: 3.718064     # s after frame 1
    release_frame: 745         # first frame at or after the release
    theta0: 1.583134           # rad (90.71 deg), resting angle
    trigger_accel: 23.460      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t08.csv
    experiment: 1
    load: 1                    # kg
    trial: 8
    release_time: 3.623267     # s after frame 1
    release_frame: 726         # first frame at or after the release
    theta0: 1.548154           # rad (88.70 deg), resting angle
    trigger_accel: 15.933      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t09.csv
    experiment: 1
    load: 1                    # kg
    trial: 9
    release_time: 1.963057     # s after frame 1
    release_frame: 394         # first frame at or after the release
    theta0: 1.519930           # rad (87.09 deg), resting angle
    trigger_accel: 15.515      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t10.csv
    experiment: 1
    load: 1                    # kg
    trial: 10
    release_time: 1.570029     # s after frame 1
    release_frame: 316         # first frame at or after the release
    theta0: 1.561033           # rad (89.44 deg), resting angle
    trigger_accel: 20.572      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_2kg_t11.csv
    experiment: 1
    load: 2                    # kg
    trial: 11
    release_time: 3.135326     # s after frame 1
    release_frame: 629         # first frame at or after the release
    theta0: 1.574101           # rad (90.19 deg), resting angle
    trigger_accel: 17.298      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_2kg_t12.csv
    experiment: 1
    load: 2                    # kg
    trial: 12
    release_time: 0.829524     # s after frame 1
    release_frame: 167         # first frame at or after the release
    theta0: 1.565555           # rad (89.70 deg), resting angle
    trigger_accel: 16.312      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_2kg_t13.csv
    experiment: 1
    load: 2                    # kg
    trial: 13
    release_time: 2.344894     # s after frame 1
    release_frame: 470         # first frame at or after the release
    theta0: 1.556285           # rad (89.17 deg), resting angle
    trigger_accel: 21.013      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t14.csv
    experiment: 1
    load: 0                    # kg
    trial: 14
    release_time: 1.713944     # s after frame 1
    release_frame: 344         # first frame at or after the release
    theta0: 1.564513           # rad (89.64 deg), resting angle
    trigger_accel: 21.837      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t15.csv
    experiment: 1
    load: 0                    # kg
    trial: 15
    release_time: 3.572788     # s after frame 1
    release_frame: 716         # first frame at or after the release
    theta0: 1.556728           # rad (89.19 deg), resting angle
    trigger_accel: 18.972      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t16.csv
    experiment: 1
    load: 0                    # kg
    trial: 16
    release_time: 3.979470     # s after frame 1
    release_frame: 797         # first frame at or after the release
    theta0: 1.588780           # rad (91.03 deg), resting angle
    trigger_accel: 15.584      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t01.csv
    experiment: 2
    load: 0                    # kg
    trial: 1
    release_time: 4.709095     # s after frame 1
    release_frame: 943         # first frame at or after the release
    theta0: 2.618230           # rad (150.01 deg), resting angle
    trigger_accel: 15.220      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t02.csv
    experiment: 2
    load: 0                    # kg
    trial: 2
    release_time: 3.686007     # s after frame 1
    release_frame: 739         # first frame at or after the release
    theta0: 2.580611           # rad (147.86 deg), resting angle
    trigger_accel: 17.387      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t03.csv
    experiment: 2
    load: 0                    # kg
    trial: 3
    release_time: 1.773221     # s after frame 1
    release_frame: 356         # first frame at or after the release
    theta0: 2.621502           # rad (150.20 deg), resting angle
    trigger_accel: 18.611      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t04.csv
    experiment: 2
    load: 0                    # kg
    trial: 4
    release_time: 2.540031     # s after frame 1
    release_frame: 510         # first frame at or after the release
    theta0: 2.641107           # rad (151.32 deg), resting angle
    trigger_accel: 15.763      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t05.csv
    experiment: 2
    load: 0                    # kg
    trial: 5
    release_time: 4.344356     # s after frame 1
    release_frame: 870         # first frame at or after the release
    theta0: 2.629982           # rad (150.69 deg), resting angle
    trigger_accel: 18.311      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t06.csv
    experiment: 2
    load: 1                    # kg
    trial: 6
    release_time: 1.042076     # s after frame 1
    release_frame: 210         # first frame at or after the release
    theta0: 2.583587           # rad (148.03 deg), resting angle
    trigger_accel: 23.044      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t07.csv
    experiment: 2
    load: 1                    # kg
    trial: 7
    release_time: 2.554887     # s after frame 1
    release_frame: 512         # first frame at or after the release
    theta0: 2.627328           # rad (150.53 deg), resting angle
    trigger_accel: 23.933      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t08.csv
    experiment: 2
    load: 1                    # kg
    trial: 8
    release_time: 4.014454     # s after frame 1
    release_frame: 804         # first frame at or after the release
    theta0: 2.642062           # rad (151.38 deg), resting angle
    trigger_accel: 24.403      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t09.csv
    experiment: 2
    load: 1                    # kg
    trial: 9
    release_time: 2.097995     # s after frame 1
    release_frame: 421         # first frame at or after the release
    theta0: 2.603562           # rad (149.17 deg), resting angle
    trigger_accel: 21.167      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t10.csv
    experiment: 2
    load: 1                    # kg
    trial: 10
    release_time: 3.409036     # s after frame 1
    release_frame: 683         # first frame at or after the release
    theta0: 2.616099           # rad (149.89 deg), resting angle
    trigger_accel: 20.261      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_2kg_t11.csv
    experiment: 2
    load: 2                    # kg
    trial: 11
    release_time: 4.375827     # s after frame 1
    release_frame: 877         # first frame at or after the release
    theta0: 2.604423           # rad (149.22 deg), resting angle
    trigger_accel: 19.911      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_2kg_t12.csv
    experiment: 2
    load: 2                    # kg
    trial: 12
    release_time: 1.578071     # s after frame 1
    release_frame: 317         # first frame at or after the release
    theta0: 2.625961           # rad (150.46 deg), resting angle
    trigger_accel: 22.661      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_2kg_t13.csv
    experiment: 2
    load: 2                    # kg
    trial: 13
    release_time: 1.668693     # s after frame 1
    release_frame: 335         # first frame at or after the release
    theta0: 2.635680           # rad (151.01 deg), resting angle
    trigger_accel: 20.172      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t14.csv
    experiment: 2
    load: 0                    # kg
    trial: 14
    release_time: 1.590173     # s after frame 1
    release_frame: 320         # first frame at or after the release
    theta0: 2.616481           # rad (149.91 deg), resting angle
    trigger_accel: 18.457      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t15.csv
    experiment: 2
    load: 0                    # kg
    trial: 15
    release_time: 3.199333     # s after frame 1
    release_frame: 641         # first frame at or after the release
    theta0: 2.633531           # rad (150.89 deg), resting angle
    trigger_accel: 21.015      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t16.csv
    experiment: 2
    load: 0                    # kg
    trial: 16
    release_time: 0.991049     # s after frame 1
    release_frame: 200         # first frame at or after the release
    theta0: 2.604421           # rad (149.22 deg), resting angle
    trigger_accel: 24.415      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t01.csv
    experiment: 3
    load: 0                    # kg
    trial: 1
    release_time: 4.706764     # s after frame 1
    release_frame: 943         # first frame at or after the release
    theta0: 0.777518           # rad (44.55 deg), resting angle
    trigger_accel: 16.656      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t02.csv
    experiment: 3
    load: 0                    # kg
    trial: 2
    release_time: 1.374495     # s after frame 1
    release_frame: 276         # first frame at or after the release
    theta0: 0.760259           # rad (43.56 deg), resting angle
    trigger_accel: 20.790      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t03.csv
    experiment: 3
    load: 0                    # kg
    trial: 3
    release_time: 0.642667     # s after frame 1
    release_frame: 130         # first frame at or after the release
    theta0: 0.794015           # rad (45.49 deg), resting angle
    trigger_accel: 23.729      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t04.csv
    experiment: 3
    load: 0                    # kg
    trial: 4
    release_time: 3.290972     # s after frame 1
    release_frame: 660         # first frame at or after the release
    theta0: 0.795418           # rad (45.57 deg), resting angle
    trigger_accel: 20.103      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t05.csv
    experiment: 3
    load: 0                    # kg
    trial: 5
    release_time: 2.944768     # s after frame 1
    release_frame: 590         # first frame at or after the release
    theta0: 0.798779           # rad (45.77 deg), resting angle
    trigger_accel: 18.710      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t06.csv
    experiment: 3
    load: 1                    # kg
    trial: 6
    release_time: 0.799793     # s after frame 1
    release_frame: 161         # first frame at or after the release
    theta0: 0.806790           # rad (46.23 deg), resting angle
    trigger_accel: 20.056      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t07.csv
    experiment: 3
    load: 1                    # kg
    trial: 7
    release_time: 0.886765     # s after frame 1
    release_frame: 179         # first frame at or after the release
    theta0: 0.769508           # rad (44.09 deg), resting angle
    trigger_accel: 21.481      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t08.csv
    experiment: 3
    load: 1                    # kg
    trial: 8
    release_time: 1.754258     # s after frame 1
    release_frame: 352         # first frame at or after the release
    theta0: 0.769861           # rad (44.11 deg), resting angle
    trigger_accel: 19.490      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t09.csv
    experiment: 3
    load: 1                    # kg
    trial: 9
    release_time: 2.458055     # s after frame 1
    release_frame: 493         # first frame at or after the release
    theta0: 0.782250           # rad (44.82 deg), resting angle
    trigger_accel: 17.335      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t10.csv
    experiment: 3
    load: 1                    # kg
    trial: 10
    release_time: 2.519246     # s after frame 1
    release_frame: 505         # first frame at or after the release
    theta0: 0.804637           # rad (46.10 deg), resting angle
    trigger_accel: 20.621      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_2kg_t11.csv
    experiment: 3
    load: 2                    # kg
    trial: 11
    release_time: 1.411962     # s after frame 1
    release_frame: 284         # first frame at or after the release
    theta0: 0.789600           # rad (45.24 deg), resting angle
    trigger_accel: 20.891      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_2kg_t12.csv
    experiment: 3
    load: 2                    # kg
    trial: 12
    release_time: 1.452341     # s after frame 1
    release_frame: 292         # first frame at or after the release
    theta0: 0.748982           # rad (42.91 deg), resting angle
    trigger_accel: 22.281      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_2kg_t13.csv
    experiment: 3
    load: 2                    # kg
    trial: 13
    release_time: 3.560040     # s after frame 1
    release_frame: 714         # first frame at or after the release
    theta0: 0.781009           # rad (44.75 deg), resting angle
    trigger_accel: 17.241      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t14.csv
    experiment: 3
    load: 0                    # kg
    trial: 14
    release_time: 1.196683     # s after frame 1
    release_frame: 241         # first frame at or after the release
    theta0: 0.746024           # rad (42.74 deg), resting angle
    trigger_accel: 19.628      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t15.csv
    experiment: 3
    load: 0                    # kg
    trial: 15
    release_time: 1.457119     # s after frame 1
    release_frame: 293         # first frame at or after the release
    theta0: 0.776352           # rad (44.48 deg), resting angle
    trigger_accel: 15.525      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t16.csv
    experiment: 3
    load: 0                    # kg
    trial: 16
    release_time: 2.134033     # s after frame 1
    release_frame: 428         # first frame at or after the release
    theta0: 0.777699           # rad (44.56 deg), resting angle
    trigger_accel: 15.733      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
