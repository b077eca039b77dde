# Manifest of a synthetic protocol written by armfit_synth: what each recording holds
# (release instant, resting angle, faults). Like the truth file it is the generator's
# hidden side: the fit must never read it.
synthetic: true
subject: P3
subject_file: "data/demo/gravity_moment_error.yaml"
truth_file: "data/demo/truth/gravity_moment_error.truth.yaml"
seed: 111
rate_hz: 200
frames: 2000        # per trial; frame k at (k - 1) / rate_hz
qc_window: 2      # s after the release: a gap here spoils the trial
format: angle      # t,theta files: 0.5 s of rest before the detected release, 2.5 s after
effects: [gravity_moment_error]  # hidden, see the truth file
trials:
  - file: exp1_0kg_t01.csv
    experiment: 1
    load: 0                    # kg
    trial: 1
    release_time: 1.370628     # s after frame 1
    release_frame: 276         # first frame at or after the release
    theta0: 1.568434           # rad (89.86 deg), resting angle
    trigger_accel: 17.089      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t02.csv
    experiment: 1
    load: 0                    # kg
    trial: 2
    release_time: 2.770761     # s after frame 1
    release_frame: 556         # first frame at or after the release
    theta0: 1.550171           # rad (88.82 deg), resting angle
    trigger_accel: 18.426      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t03.csv
    experiment: 1
    load: 0                    # kg
    trial: 3
    release_time: 3.385715     # s after frame 1
    release_frame: 679         # first frame at or after the release
    theta0: 1.576701           # rad (90.34 deg), resting angle
    trigger_accel: 19.173      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t04.csv
    experiment: 1
    load: 0                    # kg
    trial: 4
    release_time: 4.773094     # s after frame 1
    release_frame: 956         # first frame at or after the release
    theta0: 1.575285           # rad (90.26 deg), resting angle
    trigger_accel: 17.149      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t05.csv
    experiment: 1
    load: 0                    # kg
    trial: 5
    release_time: 0.724570     # s after frame 1
    release_frame: 146         # first frame at or after the release
    theta0: 1.587211           # rad (90.94 deg), resting angle
    trigger_accel: 22.142      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t06.csv
    experiment: 1
    load: 1                    # kg
    trial: 6
    release_time: 2.801075     # s after frame 1
    release_frame: 562         # first frame at or after the release
    theta0: 1.545332           # rad (88.54 deg), resting angle
    trigger_accel: 23.404      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t07.csv
    experiment: 1
    load: 1                    # kg
    trial: 7
    release_time: 4.846175     # s after frame 1
    release_frame: 971         # first frame at or after the release
    theta0: 1.597178           # rad (91.51 deg), resting angle
    trigger_accel: 19.013      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t08.csv
    experiment: 1
    load: 1                    # kg
    trial: 8
    release_time: 3.469090     # s after frame 1
    release_frame: 695         # first frame at or after the release
    theta0: 1.605666           # rad (92.00 deg), resting angle
    trigger_accel: 15.537      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t09.csv
    experiment: 1
    load: 1                    # kg
    trial: 9
    release_time: 2.282381     # s after frame 1
    release_frame: 458         # first frame at or after the release
    theta0: 1.570873           # rad (90.00 deg), resting angle
    trigger_accel: 16.814      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t10.csv
    experiment: 1
    load: 1                    # kg
    trial: 10
    release_time: 1.173343     # s after frame 1
    release_frame: 236         # first frame at or after the release
    theta0: 1.568477           # rad (89.87 deg), resting angle
    trigger_accel: 21.216      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_2kg_t11.csv
    experiment: 1
    load: 2                    # kg
    trial: 11
    release_time: 0.741232     # s after frame 1
    release_frame: 150         # first frame at or after the release
    theta0: 1.522900           # rad (87.26 deg), resting angle
    trigger_accel: 23.196      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_2kg_t12.csv
    experiment: 1
    load: 2                    # kg
    trial: 12
    release_time: 4.824375     # s after frame 1
    release_frame: 966         # first frame at or after the release
    theta0: 1.583012           # rad (90.70 deg), resting angle
    trigger_accel: 23.328      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_2kg_t13.csv
    experiment: 1
    load: 2                    # kg
    trial: 13
    release_time: 2.504202     # s after frame 1
    release_frame: 502         # first frame at or after the release
    theta0: 1.564031           # rad (89.61 deg), resting angle
    trigger_accel: 23.156      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t14.csv
    experiment: 1
    load: 0                    # kg
    trial: 14
    release_time: 4.178660     # s after frame 1
    release_frame: 837         # first frame at or after the release
    theta0: 1.568657           # rad (89.88 deg), resting angle
    trigger_accel: 17.359      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t15.csv
    experiment: 1
    load: 0                    # kg
    trial: 15
    release_time: 1.772911     # s after frame 1
    release_frame: 356         # first frame at or after the release
    theta0: 1.585337           # rad (90.83 deg), resting angle
    trigger_accel: 15.123      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t16.csv
    experiment: 1
    load: 0                    # kg
    trial: 16
    release_time: 2.841494     # s after frame 1
    release_frame: 570         # first frame at or after the release
    theta0: 1.557942           # rad (89.26 deg), resting angle
    trigger_accel: 18.223      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t01.csv
    experiment: 2
    load: 0                    # kg
    trial: 1
    release_time: 2.154714     # s after frame 1
    release_frame: 432         # first frame at or after the release
    theta0: 2.614761           # rad (149.81 deg), resting angle
    trigger_accel: 22.280      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t02.csv
    experiment: 2
    load: 0                    # kg
    trial: 2
    release_time: 4.191566     # s after frame 1
    release_frame: 840         # first frame at or after the release
    theta0: 2.674327           # rad (153.23 deg), resting angle
    trigger_accel: 23.392      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t03.csv
    experiment: 2
    load: 0                    # kg
    trial: 3
    release_time: 3.904378     # s after frame 1
    release_frame: 782         # first frame at or after the release
    theta0: 2.618308           # rad (150.02 deg), resting angle
    trigger_accel: 15.284      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t04.csv
    experiment: 2
    load: 0                    # kg
    trial: 4
    release_time: 4.263826     # s after frame 1
    release_frame: 854         # first frame at or after the release
    theta0: 2.619011           # rad (150.06 deg), resting angle
    trigger_accel: 23.085      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t05.csv
    experiment: 2
    load: 0                    # kg
    trial: 5
    release_time: 1.489667     # s after frame 1
    release_frame: 299         # first frame at or after the release
    theta0: 2.605420           # rad (149.28 deg), resting angle
    trigger_accel: 20.936      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t06.csv
    experiment: 2
    load: 1                    # kg
    trial: 6
    release_time: 4.911062     # s after frame 1
    release_frame: 984         # first frame at or after the release
    theta0: 2.614437           # rad (149.80 deg), resting angle
    trigger_accel: 22.791      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t07.csv
    experiment: 2
    load: 1                    # kg
    trial: 7
    release_time: 2.966891     # s after frame 1
    release_frame: 595         # first frame at or after the release
    theta0: 2.638337           # rad (151.17 deg), resting angle
    trigger_accel: 18.134      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t08.csv
    experiment: 2
    load: 1                    # kg
    trial: 8
    release_time: 4.625699     # s after frame 1
    release_frame: 927         # first frame at or after the release
    theta0: 2.608222           # rad (149.44 deg), resting angle
    trigger_accel: 15.688      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t09.csv
    experiment: 2
    load: 1                    # kg
    trial: 9
    release_time: 1.653077     # s after frame 1
    release_frame: 332         # first frame at or after the release
    theta0: 2.587338           # rad (148.24 deg), resting angle
    trigger_accel: 20.715      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t10.csv
    experiment: 2
    load: 1                    # kg
    trial: 10
    release_time: 2.329941     # s after frame 1
    release_frame: 467         # first frame at or after the release
    theta0: 2.605283           # rad (149.27 deg), resting angle
    trigger_accel: 21.211      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_2kg_t11.csv
    experiment: 2
    load: 2                    # kg
    trial: 11
    release_time: 2.526316     # s after frame 1
    release_frame: 507         # first frame at or after the release
    theta0: 2.634504           # rad (150.95 deg), resting angle
    trigger_accel: 21.804      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_2kg_t12.csv
    experiment: 2
    load: 2                    # kg
    trial: 12
    release_time: 4.741867     # s after frame 1
    release_frame: 950         # first frame at or after the release
    theta0: 2.623042           # rad (150.29 deg), resting angle
    trigger_accel: 18.595      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_2kg_t13.csv
    experiment: 2
    load: 2                    # kg
    trial: 13
    release_time: 1.711065     # s after frame 1
    release_frame: 344         # first frame at or after the release
    theta0: 2.615947           # rad (149.88 deg), resting angle
    trigger_accel: 17.368      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t14.csv
    experiment: 2
    load: 0                    # kg
    trial: 14
    release_time: 2.453559     # s after frame 1
    release_frame: 492         # first frame at or after the release
    theta0: 2.594027           # rad (148.63 deg), resting angle
    trigger_accel: 20.299      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t15.csv
    experiment: 2
    load: 0                    # kg
    trial: 15
    release_time: 2.087828     # s after frame 1
    release_frame: 419         # first frame at or after the release
    theta0: 2.632427           # rad (150.83 deg), resting angle
    trigger_accel: 16.315      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t16.csv
    experiment: 2
    load: 0                    # kg
    trial: 16
    release_time: 1.099943     # s after frame 1
    release_frame: 221         # first frame at or after the release
    theta0: 2.639787           # rad (151.25 deg), resting angle
    trigger_accel: 19.398      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t01.csv
    experiment: 3
    load: 0                    # kg
    trial: 1
    release_time: 2.051278     # s after frame 1
    release_frame: 412         # first frame at or after the release
    theta0: 0.803481           # rad (46.04 deg), resting angle
    trigger_accel: 22.422      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t02.csv
    experiment: 3
    load: 0                    # kg
    trial: 2
    release_time: 4.918768     # s after frame 1
    release_frame: 985         # first frame at or after the release
    theta0: 0.779729           # rad (44.68 deg), resting angle
    trigger_accel: 24.319      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t03.csv
    experiment: 3
    load: 0                    # kg
    trial: 3
    release_time: 1.492949     # s after frame 1
    release_frame: 300         # first frame at or after the release
    theta0: 0.778967           # rad (44.63 deg), resting angle
    trigger_accel: 16.614      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t04.csv
    experiment: 3
    load: 0                    # kg
    trial: 4
    release_time: 4.864186     # s after frame 1
    release_frame: 974         # first frame at or after the release
    theta0: 0.801735           # rad (45.94 deg), resting angle
    trigger_accel: 15.526      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t05.csv
    experiment: 3
    load: 0                    # kg
    trial: 5
    release_time: 1.240677     # s after frame 1
    release_frame: 250         # first frame at or after the release
    theta0: 0.783126           # rad (44.87 deg), resting angle
    trigger_accel: 21.921      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t06.csv
    experiment: 3
    load: 1                    # kg
    trial: 6
    release_time: 3.668072     # s after frame 1
    release_frame: 735         # first frame at or after the release
    theta0: 0.792162           # rad (45.39 deg), resting angle
    trigger_accel: 21.377      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t07.csv
    experiment: 3
    load: 1                    # kg
    trial: 7
    release_time: 1.200894     # s after frame 1
    release_frame: 242         # first frame at or after the release
    theta0: 0.792467           # rad (45.41 deg), resting angle
    trigger_accel: 23.380      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t08.csv
    experiment: 3
    load: 1                    # kg
    trial: 8
    release_time: 2.922957     # s after frame 1
    release_frame: 586         # first frame at or after the release
    theta0: 0.827243           # rad (47.40 deg), resting angle
    trigger_accel: 22.040      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t09.csv
    experiment: 3
    load: 1                    # kg
    trial: 9
    release_time: 3.659973     # s after frame 1
    release_frame: 733         # first frame at or after the release
    theta0: 0.800648           # rad (45.87 deg), resting angle
    trigger_accel: 21.428      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t10.csv
    experiment: 3
    load: 1                    # kg
    trial: 10
    release_time: 4.432308     # s after frame 1
    release_frame: 888         # first frame at or after the release
    theta0: 0.788086           # rad (45.15 deg), resting angle
    trigger_accel: 19.511      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_2kg_t11.csv
    experiment: 3
    load: 2                    # kg
    trial: 11
    release_time: 1.357276     # s after frame 1
    release_frame: 273         # first frame at or after the release
    theta0: 0.778620           # rad (44.61 deg), resting angle
    trigger_accel: 17.544      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_2kg_t12.csv
    experiment: 3
    load: 2                    # kg
    trial: 12
    release_time: 4.328179     # s after frame 1
    release_frame: 867         # first frame at or after the release
    theta0: 0.801191           # rad (45.90 deg), resting angle
    trigger_accel: 18.885      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_2kg_t13.csv
    experiment: 3
    load: 2                    # kg
    trial: 13
    release_time: 0.638485     # s after frame 1
    release_frame: 129         # first frame at or after the release
    theta0: 0.784338           # rad (44.94 deg), resting angle
    trigger_accel: 21.158      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t14.csv
    experiment: 3
    load: 0                    # kg
    trial: 14
    release_time: 2.020578     # s after frame 1
    release_frame: 406         # first frame at or after the release
    theta0: 0.812756           # rad (46.57 deg), resting angle
    trigger_accel: 24.522      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t15.csv
    experiment: 3
    load: 0                    # kg
    trial: 15
    release_time: 4.365731     # s after frame 1
    release_frame: 875         # first frame at or after the release
    theta0: 0.763977           # rad (43.77 deg), resting angle
    trigger_accel: 19.577      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t16.csv
    experiment: 3
    load: 0                    # kg
    trial: 16
    release_time: 1.989266     # s after frame 1
    release_frame: 399         # first frame at or after the release
    theta0: 0.793816           # rad (45.48 deg), resting angle
    trigger_accel: 23.033      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
