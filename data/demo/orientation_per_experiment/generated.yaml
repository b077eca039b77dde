# Manifest of a synthetic protocol written by armfit_synth: what each recording holds
# (release instant, resting angle, faults). Like the truth file it is the generator's
# hidden side: the fit must never read it.
synthetic: true
subject: P4
subject_file: "data/demo/orientation_per_experiment.yaml"
truth_file: "data/demo/truth/orientation_per_experiment.truth.yaml"
seed: 117
rate_hz: 200
frames: 2000        # per trial; frame k at (k - 1) / rate_hz
qc_window: 2      # s after the release: a gap here spoils the trial
format: angle      # t,theta files: 0.5 s of rest before the detected release, 2.5 s after
effects: [orientation_per_experiment]  # hidden, see the truth file
trials:
  - file: exp1_0kg_t01.csv
    experiment: 1
    load: 0                    # kg
    trial: 1
    release_time: 0.960774     # s after frame 1
    release_frame: 194         # first frame at or after the release
    theta0: 1.575099           # rad (90.25 deg), resting angle
    trigger_accel: 16.193      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t02.csv
    experiment: 1
    load: 0                    # kg
    trial: 2
    release_time: 4.748808     # s after frame 1
    release_frame: 951         # first frame at or after the release
    theta0: 1.579261           # rad (90.48 deg), resting angle
    trigger_accel: 18.855      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t03.csv
    experiment: 1
    load: 0                    # kg
    trial: 3
    release_time: 3.688898     # s after frame 1
    release_frame: 739         # first frame at or after the release
    theta0: 1.541347           # rad (88.31 deg), resting angle
    trigger_accel: 18.688      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t04.csv
    experiment: 1
    load: 0                    # kg
    trial: 4
    release_time: 0.688372     # s after frame 1
    release_frame: 139         # first frame at or after the release
    theta0: 1.571502           # rad (90.04 deg), resting angle
    trigger_accel: 17.869      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t05.csv
    experiment: 1
    load: 0                    # kg
    trial: 5
    release_time: 1.768180     # s after frame 1
    release_frame: 355         # first frame at or after the release
    theta0: 1.577003           # rad (90.36 deg), resting angle
    trigger_accel: 21.499      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t06.csv
    experiment: 1
    load: 1                    # kg
    trial: 6
    release_time: 2.869832     # s after frame 1
    release_frame: 575         # first frame at or after the release
    theta0: 1.564756           # rad (89.65 deg), resting angle
    trigger_accel: 19.532      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t07.csv
    experiment: 1
    load: 1                    # kg
    trial: 7
    release_time: 3.233578     # s after frame 1
    release_frame: 648         # first frame at or after the release
    theta0: 1.544481           # rad (88.49 deg), resting angle
    trigger_accel: 19.493      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t08.csv
    experiment: 1
    load: 1                    # kg
    trial: 8
    release_time: 4.845392     # s after frame 1
    release_frame: 971         # first frame at or after the release
    theta0: 1.563868           # rad (89.60 deg), resting angle
    trigger_accel: 23.822      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t09.csv
    experiment: 1
    load: 1                    # kg
    trial: 9
    release_time: 4.360291     # s after frame 1
    release_frame: 874         # first frame at or after the release
    theta0: 1.558719           # rad (89.31 deg), resting angle
    trigger_accel: 17.394      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t10.csv
    experiment: 1
    load: 1                    # kg
    trial: 10
    release_time: 3.020110     # s after frame 1
    release_frame: 606         # first frame at or after the release
    theta0: 1.575568           # rad (90.27 deg), resting angle
    trigger_accel: 20.277      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_2kg_t11.csv
    experiment: 1
    load: 2                    # kg
    trial: 11
    release_time: 1.849825     # s after frame 1
    release_frame: 371         # first frame at or after the release
    theta0: 1.596351           # rad (91.46 deg), resting angle
    trigger_accel: 23.928      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_2kg_t12.csv
    experiment: 1
    load: 2                    # kg
    trial: 12
    release_time: 0.889849     # s after frame 1
    release_frame: 179         # first frame at or after the release
    theta0: 1.578892           # rad (90.46 deg), resting angle
    trigger_accel: 22.378      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_2kg_t13.csv
    experiment: 1
    load: 2                    # kg
    trial: 13
    release_time: 4.145494     # s after frame 1
    release_frame: 831         # first frame at or after the release
    theta0: 1.576535           # rad (90.33 deg), resting angle
    trigger_accel: 22.907      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t14.csv
    experiment: 1
    load: 0                    # kg
    trial: 14
    release_time: 4.347959     # s after frame 1
    release_frame: 871         # first frame at or after the release
    theta0: 1.565430           # rad (89.69 deg), resting angle
    trigger_accel: 15.154      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t15.csv
    experiment: 1
    load: 0                    # kg
    trial: 15
    release_time: 2.616337     # s after frame 1
    release_frame: 525         # first frame at or after the release
    theta0: 1.604541           # rad (91.93 deg), resting angle
    trigger_accel: 22.021      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t16.csv
    experiment: 1
    load: 0                    # kg
    trial: 16
    release_time: 4.166753     # s after frame 1
    release_frame: 835         # first frame at or after the release
    theta0: 1.560180           # rad (89.39 deg), resting angle
    trigger_accel: 20.608      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t01.csv
    experiment: 2
    load: 0                    # kg
    trial: 1
    release_time: 1.277871     # s after frame 1
    release_frame: 257         # first frame at or after the release
    theta0: 2.611717           # rad (149.64 deg), resting angle
    trigger_accel: 15.445      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t02.csv
    experiment: 2
    load: 0                    # kg
    trial: 2
    release_time: 4.998849     # s after frame 1
    release_frame: 1001        # first frame at or after the release
    theta0: 2.581548           # rad (147.91 deg), resting angle
    trigger_accel: 22.158      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t03.csv
    experiment: 2
    load: 0                    # kg
    trial: 3
    release_time: 4.416770     # s after frame 1
    release_frame: 885         # first frame at or after the release
    theta0: 2.634929           # rad (150.97 deg), resting angle
    trigger_accel: 23.256      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t04.csv
    experiment: 2
    load: 0                    # kg
    trial: 4
    release_time: 1.959420     # s after frame 1
    release_frame: 393         # first frame at or after the release
    theta0: 2.638627           # rad (151.18 deg), resting angle
    trigger_accel: 20.276      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t05.csv
    experiment: 2
    load: 0                    # kg
    trial: 5
    release_time: 2.446145     # s after frame 1
    release_frame: 491         # first frame at or after the release
    theta0: 2.634640           # rad (150.95 deg), resting angle
    trigger_accel: 23.165      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t06.csv
    experiment: 2
    load: 1                    # kg
    trial: 6
    release_time: 2.290246     # s after frame 1
    release_frame: 460         # first frame at or after the release
    theta0: 2.632075           # rad (150.81 deg), resting angle
    trigger_accel: 17.864      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t07.csv
    experiment: 2
    load: 1                    # kg
    trial: 7
    release_time: 4.605842     # s after frame 1
    release_frame: 923         # first frame at or after the release
    theta0: 2.607057           # rad (149.37 deg), resting angle
    trigger_accel: 15.096      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t08.csv
    experiment: 2
    load: 1                    # kg
    trial: 8
    release_time: 2.339016     # s after frame 1
    release_frame: 469         # first frame at or after the release
    theta0: 2.613250           # rad (149.73 deg), resting angle
    trigger_accel: 23.958      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t09.csv
    experiment: 2
    load: 1                    # kg
    trial: 9
    release_time: 3.877109     # s after frame 1
    release_frame: 777         # first frame at or after the release
    theta0: 2.623304           # rad (150.30 deg), resting angle
    trigger_accel: 23.124      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t10.csv
    experiment: 2
    load: 1                    # kg
    trial: 10
    release_time: 4.874487     # s after frame 1
    release_frame: 976         # first frame at or after the release
    theta0: 2.599540           # rad (148.94 deg), resting angle
    trigger_accel: 24.863      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_2kg_t11.csv
    experiment: 2
    load: 2                    # kg
    trial: 11
    release_time: 2.377143     # s after frame 1
    release_frame: 477         # first frame at or after the release
    theta0: 2.624517           # rad (150.37 deg), resting angle
    trigger_accel: 15.433      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_2kg_t12.csv
    experiment: 2
    load: 2                    # kg
    trial: 12
    release_time: 2.994220     # s after frame 1
    release_frame: 600         # first frame at or after the release
    theta0: 2.624705           # rad (150.38 deg), resting angle
    trigger_accel: 18.913      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_2kg_t13.csv
    experiment: 2
    load: 2                    # kg
    trial: 13
    release_time: 3.863325     # s after frame 1
    release_frame: 774         # first frame at or after the release
    theta0: 2.627156           # rad (150.52 deg), resting angle
    trigger_accel: 24.409      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t14.csv
    experiment: 2
    load: 0                    # kg
    trial: 14
    release_time: 4.834862     # s after frame 1
    release_frame: 968         # first frame at or after the release
    theta0: 2.586961           # rad (148.22 deg), resting angle
    trigger_accel: 18.816      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t15.csv
    experiment: 2
    load: 0                    # kg
    trial: 15
    release_time: 3.948555     # s after frame 1
    release_frame: 791         # first frame at or after the release
    theta0: 2.599414           # rad (148.94 deg), resting angle
    trigger_accel: 22.784      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t16.csv
    experiment: 2
    load: 0                    # kg
    trial: 16
    release_time: 3.749995     # s after frame 1
    release_frame: 751         # first frame at or after the release
    theta0: 2.609770           # rad (149.53 deg), resting angle
    trigger_accel: 24.053      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t01.csv
    experiment: 3
    load: 0                    # kg
    trial: 1
    release_time: 0.585384     # s after frame 1
    release_frame: 119         # first frame at or after the release
    theta0: 0.797623           # rad (45.70 deg), resting angle
    trigger_accel: 20.840      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t02.csv
    experiment: 3
    load: 0                    # kg
    trial: 2
    release_time: 4.961959     # s after frame 1
    release_frame: 994         # first frame at or after the release
    theta0: 0.760179           # rad (43.56 deg), resting angle
    trigger_accel: 19.860      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t03.csv
    experiment: 3
    load: 0                    # kg
    trial: 3
    release_time: 2.443371     # s after frame 1
    release_frame: 490         # first frame at or after the release
    theta0: 0.767578           # rad (43.98 deg), resting angle
    trigger_accel: 17.386      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t04.csv
    experiment: 3
    load: 0                    # kg
    trial: 4
    release_time: 1.316279     # s after frame 1
    release_frame: 265         # first frame at or after the release
    theta0: 0.766561           # rad (43.92 deg), resting angle
    trigger_accel: 22.553      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t05.csv
    experiment: 3
    load: 0                    # kg
    trial: 5
    release_time: 2.049515     # s after frame 1
    release_frame: 411         # first frame at or after the release
    theta0: 0.826542           # rad (47.36 deg), resting angle
    trigger_accel: 19.214      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t06.csv
    experiment: 3
    load: 1                    # kg
    trial: 6
    release_time: 3.965479     # s after frame 1
    release_frame: 795         # first frame at or after the release
    theta0: 0.808919           # rad (46.35 deg), resting angle
    trigger_accel: 15.996      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t07.csv
    experiment: 3
    load: 1                    # kg
    trial: 7
    release_time: 3.557785     # s after frame 1
    release_frame: 713         # first frame at or after the release
    theta0: 0.788090           # rad (45.15 deg), resting angle
    trigger_accel: 24.969      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t08.csv
    experiment: 3
    load: 1                    # kg
    trial: 8
    release_time: 4.196134     # s after frame 1
    release_frame: 841         # first frame at or after the release
    theta0: 0.790017           # rad (45.26 deg), resting angle
    trigger_accel: 22.221      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t09.csv
    experiment: 3
    load: 1                    # kg
    trial: 9
    release_time: 1.653725     # s after frame 1
    release_frame: 332         # first frame at or after the release
    theta0: 0.803928           # rad (46.06 deg), resting angle
    trigger_accel: 19.901      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t10.csv
    experiment: 3
    load: 1                    # kg
    trial: 10
    release_time: 0.665651     # s after frame 1
    release_frame: 135         # first frame at or after the release
    theta0: 0.795598           # rad (45.58 deg), resting angle
    trigger_accel: 17.913      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_2kg_t11.csv
    experiment: 3
    load: 2                    # kg
    trial: 11
    release_time: 4.652007     # s after frame 1
    release_frame: 932         # first frame at or after the release
    theta0: 0.812401           # rad (46.55 deg), resting angle
    trigger_accel: 22.178      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_2kg_t12.csv
    experiment: 3
    load: 2                    # kg
    trial: 12
    release_time: 0.844288     # s after frame 1
    release_frame: 170         # first frame at or after the release
    theta0: 0.796346           # rad (45.63 deg), resting angle
    trigger_accel: 21.389      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_2kg_t13.csv
    experiment: 3
    load: 2                    # kg
    trial: 13
    release_time: 4.777053     # s after frame 1
    release_frame: 957         # first frame at or after the release
    theta0: 0.783298           # rad (44.88 deg), resting angle
    trigger_accel: 17.831      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t14.csv
    experiment: 3
    load: 0                    # kg
    trial: 14
    release_time: 0.876985     # s after frame 1
    release_frame: 177         # first frame at or after the release
    theta0: 0.776905           # rad (44.51 deg), resting angle
    trigger_accel: 20.897      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t15.csv
    experiment: 3
    load: 0                    # kg
    trial: 15
    release_time: 4.498234     # s after frame 1
    release_frame: 901         # first frame at or after the release
    theta0: 0.805318           # rad (46.14 deg), resting angle
    trigger_accel: 23.081      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t16.csv
    experiment: 3
    load: 0                    # kg
    trial: 16
    release_time: 4.208559     # s after frame 1
    release_frame: 843         # first frame at or after the release
    theta0: 0.771687           # rad (44.21 deg), resting angle
    trigger_accel: 17.406      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
