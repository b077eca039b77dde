# Manifest of a synthetic protocol written by armfit_synth: what each recording holds
# (release instant, resting angle, faults). Like the truth file it is the generator's
# hidden side: the fit must never read it.
synthetic: true
subject: P3
subject_file: "data/demo/none_P3.yaml"
truth_file: "data/demo/truth/none_P3.truth.yaml"
seed: 103
rate_hz: 200
frames: 2000        # per trial; frame k at (k - 1) / rate_hz
qc_window: 2      # s after the release: a gap here spoils the trial
format: angle      # t,theta files: 0.5 s of rest before the detected release, 2.5 s after
trials:
  - file: exp1_0kg_t01.csv
    experiment: 1
    load: 0                    # kg
    trial: 1
    release_time: 2.242373     # s after frame 1
    release_frame: 450         # first frame at or after the release
    theta0: 1.563510           # rad (89.58 deg), resting angle
    trigger_accel: 15.380      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t02.csv
    experiment: 1
    load: 0                    # kg
    trial: 2
    release_time: 4.565904     # s after frame 1
    release_frame: 915         # first frame at or after the release
    theta0: 1.579133           # rad (90.48 deg), resting angle
    trigger_accel: 17.602      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t03.csv
    experiment: 1
    load: 0                    # kg
    trial: 3
    release_time: 2.219266     # s after frame 1
    release_frame: 445         # first frame at or after the release
    theta0: 1.564449           # rad (89.64 deg), resting angle
    trigger_accel: 24.841      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t04.csv
    experiment: 1
    load: 0                    # kg
    trial: 4
    release_time: 2.871028     # s after frame 1
    release_frame: 576         # first frame at or after the release
    theta0: 1.580815           # rad (90.57 deg), resting angle
    trigger_accel: 18.393      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t05.csv
    experiment: 1
    load: 0                    # kg
    trial: 5
    release_time: 2.412055     # s after frame 1
    release_frame: 484         # first frame at or after the release
    theta0: 1.575747           # rad (90.28 deg), resting angle
    trigger_accel: 18.047      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t06.csv
    experiment: 1
    load: 1                    # kg
    trial: 6
    release_time: 4.888596     # s after frame 1
    release_frame: 979         # first frame at or after the release
    theta0: 1.588996           # rad (91.04 deg), resting angle
    trigger_accel: 15.387      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t07.csv
    experiment: 1
    load: 1                    # kg
    trial: 7
    release_time: 1.307891     # s after frame 1
    release_frame: 263         # first frame at or after the release
    theta0: 1.560010           # rad (89.38 deg), resting angle
    trigger_accel: 22.390      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t08.csv
    experiment: 1
    load: 1                    # kg
    trial: 8
    release_time: 2.409775     # s after frame 1
    release_frame: 483         # first frame at or after the release
    theta0: 1.586761           # rad (90.91 deg), resting angle
    trigger_accel: 24.674      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t09.csv
    experiment: 1
    load: 1                    # kg
    trial: 9
    release_time: 2.293449     # s after frame 1
    release_frame: 460         # first frame at or after the release
    theta0: 1.561387           # rad (89.46 deg), resting angle
    trigger_accel: 15.418      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t10.csv
    experiment: 1
    load: 1                    # kg
    trial: 10
    release_time: 2.746070     # s after frame 1
    release_frame: 551         # first frame at or after the release
    theta0: 1.573166           # rad (90.14 deg), resting angle
    trigger_accel: 16.487      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_2kg_t11.csv
    experiment: 1
    load: 2                    # kg
    trial: 11
    release_time: 4.705419     # s after frame 1
    release_frame: 943         # first frame at or after the release
    theta0: 1.536791           # rad (88.05 deg), resting angle
    trigger_accel: 17.473      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_2kg_t12.csv
    experiment: 1
    load: 2                    # kg
    trial: 12
    release_time: 1.119686     # s after frame 1
    release_frame: 225         # first frame at or after the release
    theta0: 1.581424           # rad (90.61 deg), resting angle
    trigger_accel: 18.759      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_2kg_t13.csv
    experiment: 1
    load: 2                    # kg
    trial: 13
    release_time: 4.953338     # s after frame 1
    release_frame: 992         # first frame at or after the release
    theta0: 1.549304           # rad (88.77 deg), resting angle
    trigger_accel: 24.196      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t14.csv
    experiment: 1
    load: 0                    # kg
    trial: 14
    release_time: 0.712776     # s after frame 1
    release_frame: 144         # first frame at or after the release
    theta0: 1.583001           # rad (90.70 deg), resting angle
    trigger_accel: 21.941      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t15.csv
    experiment: 1
    load: 0                    # kg
    trial: 15
    release_time: 2.658746     # s after frame 1
    release_frame: 533         # first frame at or after the release
    theta0: 1.573159           # rad (90.14 deg), resting angle
    trigger_accel: 24.119      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t16.csv
    experiment: 1
    load: 0                    # kg
    trial: 16
    release_time: 0.517231     # s after frame 1
    release_frame: 105         # first frame at or after the release
    theta0: 1.593902           # rad (91.32 deg), resting angle
    trigger_accel: 22.491      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t01.csv
    experiment: 2
    load: 0                    # kg
    trial: 1
    release_time: 3.280351     # s after frame 1
    release_frame: 658         # first frame at or after the release
    theta0: 2.621906           # rad (150.22 deg), resting angle
    trigger_accel: 21.610      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t02.csv
    experiment: 2
    load: 0                    # kg
    trial: 2
    release_time: 2.178383     # s after frame 1
    release_frame: 437         # first frame at or after the release
    theta0: 2.586544           # rad (148.20 deg), resting angle
    trigger_accel: 22.813      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t03.csv
    experiment: 2
    load: 0                    # kg
    trial: 3
    release_time: 2.876149     # s after frame 1
    release_frame: 577         # first frame at or after the release
    theta0: 2.624332           # rad (150.36 deg), resting angle
    trigger_accel: 18.546      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t04.csv
    experiment: 2
    load: 0                    # kg
    trial: 4
    release_time: 4.459079     # s after frame 1
    release_frame: 893         # first frame at or after the release
    theta0: 2.606744           # rad (149.36 deg), resting angle
    trigger_accel: 23.965      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t05.csv
    experiment: 2
    load: 0                    # kg
    trial: 5
    release_time: 3.194800     # s after frame 1
    release_frame: 640         # first frame at or after the release
    theta0: 2.613809           # rad (149.76 deg), resting angle
    trigger_accel: 18.535      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t06.csv
    experiment: 2
    load: 1                    # kg
    trial: 6
    release_time: 3.513887     # s after frame 1
    release_frame: 704         # first frame at or after the release
    theta0: 2.610829           # rad (149.59 deg), resting angle
    trigger_accel: 20.531      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t07.csv
    experiment: 2
    load: 1                    # kg
    trial: 7
    release_time: 2.312480     # s after frame 1
    release_frame: 464         # first frame at or after the release
    theta0: 2.641053           # rad (151.32 deg), resting angle
    trigger_accel: 17.174      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t08.csv
    experiment: 2
    load: 1                    # kg
    trial: 8
    release_time: 2.661049     # s after frame 1
    release_frame: 534         # first frame at or after the release
    theta0: 2.651894           # rad (151.94 deg), resting angle
    trigger_accel: 19.611      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t09.csv
    experiment: 2
    load: 1                    # kg
    trial: 9
    release_time: 0.581863     # s after frame 1
    release_frame: 118         # first frame at or after the release
    theta0: 2.596942           # rad (148.79 deg), resting angle
    trigger_accel: 15.577      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t10.csv
    experiment: 2
    load: 1                    # kg
    trial: 10
    release_time: 1.975910     # s after frame 1
    release_frame: 397         # first frame at or after the release
    theta0: 2.626845           # rad (150.51 deg), resting angle
    trigger_accel: 21.342      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_2kg_t11.csv
    experiment: 2
    load: 2                    # kg
    trial: 11
    release_time: 4.847493     # s after frame 1
    release_frame: 971         # first frame at or after the release
    theta0: 2.632312           # rad (150.82 deg), resting angle
    trigger_accel: 24.188      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_2kg_t12.csv
    experiment: 2
    load: 2                    # kg
    trial: 12
    release_time: 4.846506     # s after frame 1
    release_frame: 971         # first frame at or after the release
    theta0: 2.635994           # rad (151.03 deg), resting angle
    trigger_accel: 18.545      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_2kg_t13.csv
    experiment: 2
    load: 2                    # kg
    trial: 13
    release_time: 4.747981     # s after frame 1
    release_frame: 951         # first frame at or after the release
    theta0: 2.624736           # rad (150.39 deg), resting angle
    trigger_accel: 19.768      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t14.csv
    experiment: 2
    load: 0                    # kg
    trial: 14
    release_time: 2.873516     # s after frame 1
    release_frame: 576         # first frame at or after the release
    theta0: 2.577747           # rad (147.69 deg), resting angle
    trigger_accel: 15.035      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t15.csv
    experiment: 2
    load: 0                    # kg
    trial: 15
    release_time: 1.547295     # s after frame 1
    release_frame: 311         # first frame at or after the release
    theta0: 2.618481           # rad (150.03 deg), resting angle
    trigger_accel: 23.092      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t16.csv
    experiment: 2
    load: 0                    # kg
    trial: 16
    release_time: 3.670069     # s after frame 1
    release_frame: 736         # first frame at or after the release
    theta0: 2.610758           # rad (149.59 deg), resting angle
    trigger_accel: 19.035      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t01.csv
    experiment: 3
    load: 0                    # kg
    trial: 1
    release_time: 1.701710     # s after frame 1
    release_frame: 342         # first frame at or after the release
    theta0: 0.769732           # rad (44.10 deg), resting angle
    trigger_accel: 20.775      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t02.csv
    experiment: 3
    load: 0                    # kg
    trial: 2
    release_time: 0.841342     # s after frame 1
    release_frame: 170         # first frame at or after the release
    theta0: 0.776319           # rad (44.48 deg), resting angle
    trigger_accel: 17.672      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t03.csv
    experiment: 3
    load: 0                    # kg
    trial: 3
    release_time: 0.924457     # s after frame 1
    release_frame: 186         # first frame at or after the release
    theta0: 0.808084           # rad (46.30 deg), resting angle
    trigger_accel: 17.471      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t04.csv
    experiment: 3
    load: 0                    # kg
    trial: 4
    release_time: 1.794477     # s after frame 1
    release_frame: 360         # first frame at or after the release
    theta0: 0.775504           # rad (44.43 deg), resting angle
    trigger_accel: 22.309      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t05.csv
    experiment: 3
    load: 0                    # kg
    trial: 5
    release_time: 2.729612     # s after frame 1
    release_frame: 547         # first frame at or after the release
    theta0: 0.770227           # rad (44.13 deg), resting angle
    trigger_accel: 19.812      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t06.csv
    experiment: 3
    load: 1                    # kg
    trial: 6
    release_time: 4.792554     # s after frame 1
    release_frame: 960         # first frame at or after the release
    theta0: 0.778325           # rad (44.59 deg), resting angle
    trigger_accel: 16.493      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t07.csv
    experiment: 3
    load: 1                    # kg
    trial: 7
    release_time: 0.799026     # s after frame 1
    release_frame: 161         # first frame at or after the release
    theta0: 0.800310           # rad (45.85 deg), resting angle
    trigger_accel: 22.117      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t08.csv
    experiment: 3
    load: 1                    # kg
    trial: 8
    release_time: 2.870426     # s after frame 1
    release_frame: 576         # first frame at or after the release
    theta0: 0.760109           # rad (43.55 deg), resting angle
    trigger_accel: 20.505      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t09.csv
    experiment: 3
    load: 1                    # kg
    trial: 9
    release_time: 3.342866     # s after frame 1
    release_frame: 670         # first frame at or after the release
    theta0: 0.762698           # rad (43.70 deg), resting angle
    trigger_accel: 17.018      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t10.csv
    experiment: 3
    load: 1                    # kg
    trial: 10
    release_time: 1.262599     # s after frame 1
    release_frame: 254         # first frame at or after the release
    theta0: 0.759939           # rad (43.54 deg), resting angle
    trigger_accel: 19.525      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_2kg_t11.csv
    experiment: 3
    load: 2                    # kg
    trial: 11
    release_time: 3.233172     # s after frame 1
    release_frame: 648         # first frame at or after the release
    theta0: 0.804277           # rad (46.08 deg), resting angle
    trigger_accel: 15.750      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_2kg_t12.csv
    experiment: 3
    load: 2                    # kg
    trial: 12
    release_time: 2.254356     # s after frame 1
    release_frame: 452         # first frame at or after the release
    theta0: 0.791021           # rad (45.32 deg), resting angle
    trigger_accel: 15.932      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_2kg_t13.csv
    experiment: 3
    load: 2                    # kg
    trial: 13
    release_time: 3.340398     # s after frame 1
    release_frame: 670         # first frame at or after the release
    theta0: 0.800704           # rad (45.88 deg), resting angle
    trigger_accel: 17.534      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t14.csv
    experiment: 3
    load: 0                    # kg
    trial: 14
    release_time: 3.849260     # s after frame 1
    release_frame: 771         # first frame at or after the release
    theta0: 0.776436           # rad (44.49 deg), resting angle
    trigger_accel: 16.847      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t15.csv
    experiment: 3
    load: 0                    # kg
    trial: 15
    release_time: 0.593917     # s after frame 1
    release_frame: 120         # first frame at or after the release
    theta0: 0.772574           # rad (44.27 deg), resting angle
    trigger_accel: 23.223      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t16.csv
    experiment: 3
    load: 0                    # kg
    trial: 16
    release_time: 1.456605     # s after frame 1
    release_frame: 293         # first frame at or after the release
    theta0: 0.772512           # rad (44.26 deg), resting angle
    trigger_accel: 24.096      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
