# Manifest of a synthetic protocol written by armfit_synth: what each recording holds
# (release instant, resting angle, faults). Like the truth file it is the generator's
# hidden side: the fit must never read it.
synthetic: true
subject: P1
subject_file: "data/P1.yaml"
truth_file: "data/synthetic/P1.truth.yaml"
seed: 1
rate_hz: 200
frames: 2000        # per trial; frame k at (k - 1) / rate_hz
qc_window: 2      # s after the release: a gap here spoils the trial
trials:
  - file: exp1_0kg_t01.csv
    experiment: 1
    load: 0                    # kg
    trial: 1
    release_time: 4.464280     # s after frame 1
    release_frame: 894         # first frame at or after the release
    theta0: 1.580833           # rad (90.58 deg), resting angle
    trigger_accel: 24.977      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t02.csv
    experiment: 1
    load: 0                    # kg
    trial: 2
    release_time: 2.864604     # s after frame 1
    release_frame: 574         # first frame at or after the release
    theta0: 1.573541           # rad (90.16 deg), resting angle
    trigger_accel: 17.418      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t03.csv
    experiment: 1
    load: 0                    # kg
    trial: 3
    release_time: 4.256768     # s after frame 1
    release_frame: 853         # first frame at or after the release
    theta0: 1.578926           # rad (90.47 deg), resting angle
    trigger_accel: 23.021      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t04.csv
    experiment: 1
    load: 0                    # kg
    trial: 4
    release_time: 3.961288     # s after frame 1
    release_frame: 794         # first frame at or after the release
    theta0: 1.553805           # rad (89.03 deg), resting angle
    trigger_accel: 23.165      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t05.csv
    experiment: 1
    load: 0                    # kg
    trial: 5
    release_time: 4.900513     # s after frame 1
    release_frame: 982         # first frame at or after the release
    theta0: 1.570629           # rad (89.99 deg), resting angle
    trigger_accel: 22.428      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t06.csv
    experiment: 1
    load: 1                    # kg
    trial: 6
    release_time: 1.993573     # s after frame 1
    release_frame: 400         # first frame at or after the release
    theta0: 1.562798           # rad (89.54 deg), resting angle
    trigger_accel: 17.762      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t07.csv
    experiment: 1
    load: 1                    # kg
    trial: 7
    release_time: 3.977952     # s after frame 1
    release_frame: 797         # first frame at or after the release
    theta0: 1.576789           # rad (90.34 deg), resting angle
    trigger_accel: 20.353      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t08.csv
    experiment: 1
    load: 1                    # kg
    trial: 8
    release_time: 2.522078     # s after frame 1
    release_frame: 506         # first frame at or after the release
    theta0: 1.574402           # rad (90.21 deg), resting angle
    trigger_accel: 17.794      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t09.csv
    experiment: 1
    load: 1                    # kg
    trial: 9
    release_time: 3.673151     # s after frame 1
    release_frame: 736         # first frame at or after the release
    theta0: 1.557006           # rad (89.21 deg), resting angle
    trigger_accel: 17.131      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t10.csv
    experiment: 1
    load: 1                    # kg
    trial: 10
    release_time: 4.975867     # s after frame 1
    release_frame: 997         # first frame at or after the release
    theta0: 1.543188           # rad (88.42 deg), resting angle
    trigger_accel: 23.079      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_2kg_t11.csv
    experiment: 1
    load: 2                    # kg
    trial: 11
    release_time: 2.903313     # s after frame 1
    release_frame: 582         # first frame at or after the release
    theta0: 1.585187           # rad (90.82 deg), resting angle
    trigger_accel: 15.911      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_2kg_t12.csv
    experiment: 1
    load: 2                    # kg
    trial: 12
    release_time: 2.516346     # s after frame 1
    release_frame: 505         # first frame at or after the release
    theta0: 1.570584           # rad (89.99 deg), resting angle
    trigger_accel: 21.753      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_2kg_t13.csv
    experiment: 1
    load: 2                    # kg
    trial: 13
    release_time: 2.750677     # s after frame 1
    release_frame: 552         # first frame at or after the release
    theta0: 1.557089           # rad (89.21 deg), resting angle
    trigger_accel: 20.156      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t14.csv
    experiment: 1
    load: 0                    # kg
    trial: 14
    release_time: 1.265941     # s after frame 1
    release_frame: 255         # first frame at or after the release
    theta0: 1.559201           # rad (89.34 deg), resting angle
    trigger_accel: 18.058      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t15.csv
    experiment: 1
    load: 0                    # kg
    trial: 15
    release_time: 3.535231     # s after frame 1
    release_frame: 709         # first frame at or after the release
    theta0: 1.562145           # rad (89.50 deg), resting angle
    trigger_accel: 21.171      # m/s^2, trigger block
    not_relaxed: false
    gaps:
      - {marker: ShoTop, first_frame: 321, frames: 11, start_after_release: -1.935, end_after_release: -1.885, in_qc_window: false}
  - file: exp1_0kg_t16.csv
    experiment: 1
    load: 0                    # kg
    trial: 16
    release_time: 1.898799     # s after frame 1
    release_frame: 381         # first frame at or after the release
    theta0: 1.568911           # rad (89.89 deg), resting angle
    trigger_accel: 19.389      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t01.csv
    experiment: 2
    load: 0                    # kg
    trial: 1
    release_time: 1.478859     # s after frame 1
    release_frame: 297         # first frame at or after the release
    theta0: 2.597145           # rad (148.81 deg), resting angle
    trigger_accel: 23.417      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t02.csv
    experiment: 2
    load: 0                    # kg
    trial: 2
    release_time: 0.564255     # s after frame 1
    release_frame: 114         # first frame at or after the release
    theta0: 2.610446           # rad (149.57 deg), resting angle
    trigger_accel: 19.369      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t03.csv
    experiment: 2
    load: 0                    # kg
    trial: 3
    release_time: 0.712591     # s after frame 1
    release_frame: 144         # first frame at or after the release
    theta0: 2.660328           # rad (152.43 deg), resting angle
    trigger_accel: 20.339      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t04.csv
    experiment: 2
    load: 0                    # kg
    trial: 4
    release_time: 0.789181     # s after frame 1
    release_frame: 159         # first frame at or after the release
    theta0: 2.604725           # rad (149.24 deg), resting angle
    trigger_accel: 21.241      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t05.csv
    experiment: 2
    load: 0                    # kg
    trial: 5
    release_time: 3.112632     # s after frame 1
    release_frame: 624         # first frame at or after the release
    theta0: 2.648558           # rad (151.75 deg), resting angle
    trigger_accel: 21.683      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t06.csv
    experiment: 2
    load: 1                    # kg
    trial: 6
    release_time: 2.835539     # s after frame 1
    release_frame: 569         # first frame at or after the release
    theta0: 2.640689           # rad (151.30 deg), resting angle
    trigger_accel: 18.784      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t07.csv
    experiment: 2
    load: 1                    # kg
    trial: 7
    release_time: 0.782311     # s after frame 1
    release_frame: 158         # first frame at or after the release
    theta0: 2.618943           # rad (150.05 deg), resting angle
    trigger_accel: 22.926      # m/s^2, trigger block
    not_relaxed: false
    gaps:
      - {marker: ShoRea, first_frame: 324, frames: 9, start_after_release: 0.833, end_after_release: 0.873, in_qc_window: true}
  - file: exp2_1kg_t08.csv
    experiment: 2
    load: 1                    # kg
    trial: 8
    release_time: 2.214536     # s after frame 1
    release_frame: 444         # first frame at or after the release
    theta0: 2.616029           # rad (149.89 deg), resting angle
    trigger_accel: 19.951      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t09.csv
    experiment: 2
    load: 1                    # kg
    trial: 9
    release_time: 3.844907     # s after frame 1
    release_frame: 770         # first frame at or after the release
    theta0: 2.641959           # rad (151.37 deg), resting angle
    trigger_accel: 21.003      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t10.csv
    experiment: 2
    load: 1                    # kg
    trial: 10
    release_time: 1.193489     # s after frame 1
    release_frame: 240         # first frame at or after the release
    theta0: 2.606450           # rad (149.34 deg), resting angle
    trigger_accel: 23.477      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_2kg_t11.csv
    experiment: 2
    load: 2                    # kg
    trial: 11
    release_time: 0.670144     # s after frame 1
    release_frame: 136         # first frame at or after the release
    theta0: 2.600331           # rad (148.99 deg), resting angle
    trigger_accel: 19.958      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_2kg_t12.csv
    experiment: 2
    load: 2                    # kg
    trial: 12
    release_time: 0.969522     # s after frame 1
    release_frame: 195         # first frame at or after the release
    theta0: 2.656872           # rad (152.23 deg), resting angle
    trigger_accel: 18.890      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_2kg_t13.csv
    experiment: 2
    load: 2                    # kg
    trial: 13
    release_time: 0.898438     # s after frame 1
    release_frame: 181         # first frame at or after the release
    theta0: 2.636107           # rad (151.04 deg), resting angle
    trigger_accel: 16.382      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t14.csv
    experiment: 2
    load: 0                    # kg
    trial: 14
    release_time: 1.396825     # s after frame 1
    release_frame: 281         # first frame at or after the release
    theta0: 2.606113           # rad (149.32 deg), resting angle
    trigger_accel: 21.703      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t15.csv
    experiment: 2
    load: 0                    # kg
    trial: 15
    release_time: 1.221855     # s after frame 1
    release_frame: 246         # first frame at or after the release
    theta0: 2.616244           # rad (149.90 deg), resting angle
    trigger_accel: 24.303      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t16.csv
    experiment: 2
    load: 0                    # kg
    trial: 16
    release_time: 3.742828     # s after frame 1
    release_frame: 750         # first frame at or after the release
    theta0: 2.596957           # rad (148.79 deg), resting angle
    trigger_accel: 15.752      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t01.csv
    experiment: 3
    load: 0                    # kg
    trial: 1
    release_time: 1.530332     # s after frame 1
    release_frame: 308         # first frame at or after the release
    theta0: 0.779908           # rad (44.69 deg), resting angle
    trigger_accel: 18.174      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t02.csv
    experiment: 3
    load: 0                    # kg
    trial: 2
    release_time: 3.751378     # s after frame 1
    release_frame: 752         # first frame at or after the release
    theta0: 0.760443           # rad (43.57 deg), resting angle
    trigger_accel: 20.829      # m/s^2, trigger block
    not_relaxed: true
    active: {muscle: biceps, force: 10} # N, constant contractile force
    gaps: []
  - file: exp3_0kg_t03.csv
    experiment: 3
    load: 0                    # kg
    trial: 3
    release_time: 4.595560     # s after frame 1
    release_frame: 921         # first frame at or after the release
    theta0: 0.778289           # rad (44.59 deg), resting angle
    trigger_accel: 18.838      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t04.csv
    experiment: 3
    load: 0                    # kg
    trial: 4
    release_time: 4.307963     # s after frame 1
    release_frame: 863         # first frame at or after the release
    theta0: 0.779633           # rad (44.67 deg), resting angle
    trigger_accel: 18.048      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t05.csv
    experiment: 3
    load: 0                    # kg
    trial: 5
    release_time: 0.869587     # s after frame 1
    release_frame: 175         # first frame at or after the release
    theta0: 0.798218           # rad (45.73 deg), resting angle
    trigger_accel: 20.173      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t06.csv
    experiment: 3
    load: 1                    # kg
    trial: 6
    release_time: 2.698082     # s after frame 1
    release_frame: 541         # first frame at or after the release
    theta0: 0.785587           # rad (45.01 deg), resting angle
    trigger_accel: 20.647      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t07.csv
    experiment: 3
    load: 1                    # kg
    trial: 7
    release_time: 1.662812     # s after frame 1
    release_frame: 334         # first frame at or after the release
    theta0: 0.799626           # rad (45.82 deg), resting angle
    trigger_accel: 20.038      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t08.csv
    experiment: 3
    load: 1                    # kg
    trial: 8
    release_time: 1.050109     # s after frame 1
    release_frame: 212         # first frame at or after the release
    theta0: 0.764190           # rad (43.78 deg), resting angle
    trigger_accel: 19.491      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t09.csv
    experiment: 3
    load: 1                    # kg
    trial: 9
    release_time: 4.539466     # s after frame 1
    release_frame: 909         # first frame at or after the release
    theta0: 0.812378           # rad (46.55 deg), resting angle
    trigger_accel: 20.012      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t10.csv
    experiment: 3
    load: 1                    # kg
    trial: 10
    release_time: 1.129898     # s after frame 1
    release_frame: 227         # first frame at or after the release
    theta0: 0.777898           # rad (44.57 deg), resting angle
    trigger_accel: 23.208      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_2kg_t11.csv
    experiment: 3
    load: 2                    # kg
    trial: 11
    release_time: 4.249415     # s after frame 1
    release_frame: 851         # first frame at or after the release
    theta0: 0.748257           # rad (42.87 deg), resting angle
    trigger_accel: 19.124      # m/s^2, trigger block
    not_relaxed: false
    gaps:
      - {marker: ShoRea, first_frame: 865, frames: 3, start_after_release: 0.071, end_after_release: 0.081, in_qc_window: true}
  - file: exp3_2kg_t12.csv
    experiment: 3
    load: 2                    # kg
    trial: 12
    release_time: 4.926300     # s after frame 1
    release_frame: 987         # first frame at or after the release
    theta0: 0.792858           # rad (45.43 deg), resting angle
    trigger_accel: 24.535      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_2kg_t13.csv
    experiment: 3
    load: 2                    # kg
    trial: 13
    release_time: 2.218204     # s after frame 1
    release_frame: 445         # first frame at or after the release
    theta0: 0.784261           # rad (44.93 deg), resting angle
    trigger_accel: 16.490      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t14.csv
    experiment: 3
    load: 0                    # kg
    trial: 14
    release_time: 4.728856     # s after frame 1
    release_frame: 947         # first frame at or after the release
    theta0: 0.781984           # rad (44.80 deg), resting angle
    trigger_accel: 15.102      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t15.csv
    experiment: 3
    load: 0                    # kg
    trial: 15
    release_time: 3.978236     # s after frame 1
    release_frame: 797         # first frame at or after the release
    theta0: 0.796770           # rad (45.65 deg), resting angle
    trigger_accel: 21.652      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t16.csv
    experiment: 3
    load: 0                    # kg
    trial: 16
    release_time: 2.154856     # s after frame 1
    release_frame: 432         # first frame at or after the release
    theta0: 0.793757           # rad (45.48 deg), resting angle
    trigger_accel: 23.228      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
