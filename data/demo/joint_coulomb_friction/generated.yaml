# Manifest of a synthetic protocol written by armfit_synth: what each recording holds
# (release instant, resting angle, faults). Like the truth file it is the generator's
# hidden side: the fit must never read it.
synthetic: true
subject: P2
subject_file: "data/demo/joint_coulomb_friction.yaml"
truth_file: "data/demo/truth/joint_coulomb_friction.truth.yaml"
seed: 107
rate_hz: 200
frames: 2000        # per trial; frame k at (k - 1) / rate_hz
qc_window: 2      # s after the release: a gap here spoils the trial
format: angle      # t,theta files: 0.5 s of rest before the detected release, 2.5 s after
effects: [joint_coulomb_friction]  # hidden, see the truth file
trials:
  - file: exp1_0kg_t01.csv
    experiment: 1
    load: 0                    # kg
    trial: 1
    release_time: 0.943469     # s after frame 1
    release_frame: 190         # first frame at or after the release
    theta0: 1.539193           # rad (88.19 deg), resting angle
    trigger_accel: 17.081      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t02.csv
    experiment: 1
    load: 0                    # kg
    trial: 2
    release_time: 4.278108     # s after frame 1
    release_frame: 857         # first frame at or after the release
    theta0: 1.558511           # rad (89.30 deg), resting angle
    trigger_accel: 24.038      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t03.csv
    experiment: 1
    load: 0                    # kg
    trial: 3
    release_time: 2.823927     # s after frame 1
    release_frame: 566         # first frame at or after the release
    theta0: 1.565702           # rad (89.71 deg), resting angle
    trigger_accel: 18.931      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t04.csv
    experiment: 1
    load: 0                    # kg
    trial: 4
    release_time: 4.888448     # s after frame 1
    release_frame: 979         # first frame at or after the release
    theta0: 1.568876           # rad (89.89 deg), resting angle
    trigger_accel: 21.179      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t05.csv
    experiment: 1
    load: 0                    # kg
    trial: 5
    release_time: 0.738037     # s after frame 1
    release_frame: 149         # first frame at or after the release
    theta0: 1.552572           # rad (88.96 deg), resting angle
    trigger_accel: 16.350      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t06.csv
    experiment: 1
    load: 1                    # kg
    trial: 6
    release_time: 3.875333     # s after frame 1
    release_frame: 777         # first frame at or after the release
    theta0: 1.550974           # rad (88.86 deg), resting angle
    trigger_accel: 18.801      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t07.csv
    experiment: 1
    load: 1                    # kg
    trial: 7
    release_time: 2.293222     # s after frame 1
    release_frame: 460         # first frame at or after the release
    theta0: 1.561174           # rad (89.45 deg), resting angle
    trigger_accel: 20.776      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t08.csv
    experiment: 1
    load: 1                    # kg
    trial: 8
    release_time: 2.126067     # s after frame 1
    release_frame: 427         # first frame at or after the release
    theta0: 1.562737           # rad (89.54 deg), resting angle
    trigger_accel: 19.821      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t09.csv
    experiment: 1
    load: 1                    # kg
    trial: 9
    release_time: 4.737705     # s after frame 1
    release_frame: 949         # first frame at or after the release
    theta0: 1.565847           # rad (89.72 deg), resting angle
    trigger_accel: 16.702      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t10.csv
    experiment: 1
    load: 1                    # kg
    trial: 10
    release_time: 0.564811     # s after frame 1
    release_frame: 114         # first frame at or after the release
    theta0: 1.579206           # rad (90.48 deg), resting angle
    trigger_accel: 16.342      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_2kg_t11.csv
    experiment: 1
    load: 2                    # kg
    trial: 11
    release_time: 4.367315     # s after frame 1
    release_frame: 875         # first frame at or after the release
    theta0: 1.580915           # rad (90.58 deg), resting angle
    trigger_accel: 16.041      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_2kg_t12.csv
    experiment: 1
    load: 2                    # kg
    trial: 12
    release_time: 4.431032     # s after frame 1
    release_frame: 888         # first frame at or after the release
    theta0: 1.569188           # rad (89.91 deg), resting angle
    trigger_accel: 24.093      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_2kg_t13.csv
    experiment: 1
    load: 2                    # kg
    trial: 13
    release_time: 2.192077     # s after frame 1
    release_frame: 440         # first frame at or after the release
    theta0: 1.563186           # rad (89.56 deg), resting angle
    trigger_accel: 24.040      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t14.csv
    experiment: 1
    load: 0                    # kg
    trial: 14
    release_time: 2.285296     # s after frame 1
    release_frame: 459         # first frame at or after the release
    theta0: 1.565967           # rad (89.72 deg), resting angle
    trigger_accel: 24.267      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t15.csv
    experiment: 1
    load: 0                    # kg
    trial: 15
    release_time: 2.974343     # s after frame 1
    release_frame: 596         # first frame at or after the release
    theta0: 1.567401           # rad (89.81 deg), resting angle
    trigger_accel: 23.545      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t16.csv
    experiment: 1
    load: 0                    # kg
    trial: 16
    release_time: 4.123463     # s after frame 1
    release_frame: 826         # first frame at or after the release
    theta0: 1.548075           # rad (88.70 deg), resting angle
    trigger_accel: 23.241      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t01.csv
    experiment: 2
    load: 0                    # kg
    trial: 1
    release_time: 2.525144     # s after frame 1
    release_frame: 507         # first frame at or after the release
    theta0: 2.601403           # rad (149.05 deg), resting angle
    trigger_accel: 21.061      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t02.csv
    experiment: 2
    load: 0                    # kg
    trial: 2
    release_time: 0.891829     # s after frame 1
    release_frame: 180         # first frame at or after the release
    theta0: 2.606911           # rad (149.37 deg), resting angle
    trigger_accel: 24.053      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t03.csv
    experiment: 2
    load: 0                    # kg
    trial: 3
    release_time: 3.888510     # s after frame 1
    release_frame: 779         # first frame at or after the release
    theta0: 2.620739           # rad (150.16 deg), resting angle
    trigger_accel: 17.718      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t04.csv
    experiment: 2
    load: 0                    # kg
    trial: 4
    release_time: 1.113202     # s after frame 1
    release_frame: 224         # first frame at or after the release
    theta0: 2.600101           # rad (148.97 deg), resting angle
    trigger_accel: 23.882      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t05.csv
    experiment: 2
    load: 0                    # kg
    trial: 5
    release_time: 4.901886     # s after frame 1
    release_frame: 982         # first frame at or after the release
    theta0: 2.623584           # rad (150.32 deg), resting angle
    trigger_accel: 15.543      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t06.csv
    experiment: 2
    load: 1                    # kg
    trial: 6
    release_time: 1.518222     # s after frame 1
    release_frame: 305         # first frame at or after the release
    theta0: 2.642798           # rad (151.42 deg), resting angle
    trigger_accel: 17.700      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t07.csv
    experiment: 2
    load: 1                    # kg
    trial: 7
    release_time: 2.469108     # s after frame 1
    release_frame: 495         # first frame at or after the release
    theta0: 2.637585           # rad (151.12 deg), resting angle
    trigger_accel: 18.074      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t08.csv
    experiment: 2
    load: 1                    # kg
    trial: 8
    release_time: 2.941381     # s after frame 1
    release_frame: 590         # first frame at or after the release
    theta0: 2.619389           # rad (150.08 deg), resting angle
    trigger_accel: 23.328      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t09.csv
    experiment: 2
    load: 1                    # kg
    trial: 9
    release_time: 2.182448     # s after frame 1
    release_frame: 438         # first frame at or after the release
    theta0: 2.620605           # rad (150.15 deg), resting angle
    trigger_accel: 16.718      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t10.csv
    experiment: 2
    load: 1                    # kg
    trial: 10
    release_time: 1.963425     # s after frame 1
    release_frame: 394         # first frame at or after the release
    theta0: 2.616815           # rad (149.93 deg), resting angle
    trigger_accel: 18.580      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_2kg_t11.csv
    experiment: 2
    load: 2                    # kg
    trial: 11
    release_time: 4.784140     # s after frame 1
    release_frame: 958         # first frame at or after the release
    theta0: 2.612945           # rad (149.71 deg), resting angle
    trigger_accel: 19.106      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_2kg_t12.csv
    experiment: 2
    load: 2                    # kg
    trial: 12
    release_time: 0.637592     # s after frame 1
    release_frame: 129         # first frame at or after the release
    theta0: 2.599752           # rad (148.95 deg), resting angle
    trigger_accel: 15.814      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_2kg_t13.csv
    experiment: 2
    load: 2                    # kg
    trial: 13
    release_time: 1.904952     # s after frame 1
    release_frame: 382         # first frame at or after the release
    theta0: 2.628521           # rad (150.60 deg), resting angle
    trigger_accel: 21.919      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t14.csv
    experiment: 2
    load: 0                    # kg
    trial: 14
    release_time: 1.872036     # s after frame 1
    release_frame: 376         # first frame at or after the release
    theta0: 2.635361           # rad (151.00 deg), resting angle
    trigger_accel: 17.799      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t15.csv
    experiment: 2
    load: 0                    # kg
    trial: 15
    release_time: 0.557489     # s after frame 1
    release_frame: 113         # first frame at or after the release
    theta0: 2.614162           # rad (149.78 deg), resting angle
    trigger_accel: 23.749      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t16.csv
    experiment: 2
    load: 0                    # kg
    trial: 16
    release_time: 2.022944     # s after frame 1
    release_frame: 406         # first frame at or after the release
    theta0: 2.602607           # rad (149.12 deg), resting angle
    trigger_accel: 23.154      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t01.csv
    experiment: 3
    load: 0                    # kg
    trial: 1
    release_time: 3.202939     # s after frame 1
    release_frame: 642         # first frame at or after the release
    theta0: 0.798525           # rad (45.75 deg), resting angle
    trigger_accel: 19.009      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t02.csv
    experiment: 3
    load: 0                    # kg
    trial: 2
    release_time: 2.644161     # s after frame 1
    release_frame: 530         # first frame at or after the release
    theta0: 0.788638           # rad (45.19 deg), resting angle
    trigger_accel: 16.768      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t03.csv
    experiment: 3
    load: 0                    # kg
    trial: 3
    release_time: 4.767029     # s after frame 1
    release_frame: 955         # first frame at or after the release
    theta0: 0.817863           # rad (46.86 deg), resting angle
    trigger_accel: 18.231      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t04.csv
    experiment: 3
    load: 0                    # kg
    trial: 4
    release_time: 3.391250     # s after frame 1
    release_frame: 680         # first frame at or after the release
    theta0: 0.791568           # rad (45.35 deg), resting angle
    trigger_accel: 15.311      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t05.csv
    experiment: 3
    load: 0                    # kg
    trial: 5
    release_time: 2.244057     # s after frame 1
    release_frame: 450         # first frame at or after the release
    theta0: 0.793840           # rad (45.48 deg), resting angle
    trigger_accel: 17.279      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t06.csv
    experiment: 3
    load: 1                    # kg
    trial: 6
    release_time: 4.275670     # s after frame 1
    release_frame: 857         # first frame at or after the release
    theta0: 0.758318           # rad (43.45 deg), resting angle
    trigger_accel: 18.632      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t07.csv
    experiment: 3
    load: 1                    # kg
    trial: 7
    release_time: 2.304324     # s after frame 1
    release_frame: 462         # first frame at or after the release
    theta0: 0.752385           # rad (43.11 deg), resting angle
    trigger_accel: 19.818      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t08.csv
    experiment: 3
    load: 1                    # kg
    trial: 8
    release_time: 3.315069     # s after frame 1
    release_frame: 665         # first frame at or after the release
    theta0: 0.803248           # rad (46.02 deg), resting angle
    trigger_accel: 17.036      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t09.csv
    experiment: 3
    load: 1                    # kg
    trial: 9
    release_time: 2.701079     # s after frame 1
    release_frame: 542         # first frame at or after the release
    theta0: 0.799039           # rad (45.78 deg), resting angle
    trigger_accel: 18.033      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t10.csv
    experiment: 3
    load: 1                    # kg
    trial: 10
    release_time: 1.458576     # s after frame 1
    release_frame: 293         # first frame at or after the release
    theta0: 0.779583           # rad (44.67 deg), resting angle
    trigger_accel: 18.636      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_2kg_t11.csv
    experiment: 3
    load: 2                    # kg
    trial: 11
    release_time: 2.535366     # s after frame 1
    release_frame: 509         # first frame at or after the release
    theta0: 0.775466           # rad (44.43 deg), resting angle
    trigger_accel: 24.688      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_2kg_t12.csv
    experiment: 3
    load: 2                    # kg
    trial: 12
    release_time: 3.554915     # s after frame 1
    release_frame: 712         # first frame at or after the release
    theta0: 0.757209           # rad (43.38 deg), resting angle
    trigger_accel: 23.663      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_2kg_t13.csv
    experiment: 3
    load: 2                    # kg
    trial: 13
    release_time: 2.781442     # s after frame 1
    release_frame: 558         # first frame at or after the release
    theta0: 0.799231           # rad (45.79 deg), resting angle
    trigger_accel: 20.089      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t14.csv
    experiment: 3
    load: 0                    # kg
    trial: 14
    release_time: 2.042540     # s after frame 1
    release_frame: 410         # first frame at or after the release
    theta0: 0.774432           # rad (44.37 deg), resting angle
    trigger_accel: 16.835      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t15.csv
    experiment: 3
    load: 0                    # kg
    trial: 15
    release_time: 4.325317     # s after frame 1
    release_frame: 867         # first frame at or after the release
    theta0: 0.779385           # rad (44.66 deg), resting angle
    trigger_accel: 24.081      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t16.csv
    experiment: 3
    load: 0                    # kg
    trial: 16
    release_time: 2.271204     # s after frame 1
    release_frame: 456         # first frame at or after the release
    theta0: 0.805734           # rad (46.17 deg), resting angle
    trigger_accel: 22.459      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
