# Manifest of a synthetic protocol written by armfit_synth: what each recording holds
# (release instant, resting angle, faults). Like the truth file it is the generator's
# hidden side: the fit must never read it.
synthetic: true
subject: P4
subject_file: "data/demo/orientation_offset.yaml"
truth_file: "data/demo/truth/orientation_offset.truth.yaml"
seed: 112
rate_hz: 200
frames: 2000        # per trial; frame k at (k - 1) / rate_hz
qc_window: 2      # s after the release: a gap here spoils the trial
format: angle      # t,theta files: 0.5 s of rest before the detected release, 2.5 s after
effects: [orientation_offset]  # hidden, see the truth file
trials:
  - file: exp1_0kg_t01.csv
    experiment: 1
    load: 0                    # kg
    trial: 1
    release_time: 2.434351     # s after frame 1
    release_frame: 488         # first frame at or after the release
    theta0: 1.575334           # rad (90.26 deg), resting angle
    trigger_accel: 20.286      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t02.csv
    experiment: 1
    load: 0                    # kg
    trial: 2
    release_time: 2.756260     # s after frame 1
    release_frame: 553         # first frame at or after the release
    theta0: 1.566445           # rad (89.75 deg), resting angle
    trigger_accel: 18.187      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t03.csv
    experiment: 1
    load: 0                    # kg
    trial: 3
    release_time: 4.087474     # s after frame 1
    release_frame: 819         # first frame at or after the release
    theta0: 1.569878           # rad (89.95 deg), resting angle
    trigger_accel: 20.457      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t04.csv
    experiment: 1
    load: 0                    # kg
    trial: 4
    release_time: 1.382016     # s after frame 1
    release_frame: 278         # first frame at or after the release
    theta0: 1.589312           # rad (91.06 deg), resting angle
    trigger_accel: 17.474      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t05.csv
    experiment: 1
    load: 0                    # kg
    trial: 5
    release_time: 4.533253     # s after frame 1
    release_frame: 908         # first frame at or after the release
    theta0: 1.560040           # rad (89.38 deg), resting angle
    trigger_accel: 22.721      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t06.csv
    experiment: 1
    load: 1                    # kg
    trial: 6
    release_time: 4.592880     # s after frame 1
    release_frame: 920         # first frame at or after the release
    theta0: 1.566219           # rad (89.74 deg), resting angle
    trigger_accel: 24.026      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t07.csv
    experiment: 1
    load: 1                    # kg
    trial: 7
    release_time: 2.109881     # s after frame 1
    release_frame: 423         # first frame at or after the release
    theta0: 1.590764           # rad (91.14 deg), resting angle
    trigger_accel: 23.785      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t08.csv
    experiment: 1
    load: 1                    # kg
    trial: 8
    release_time: 4.228525     # s after frame 1
    release_frame: 847         # first frame at or after the release
    theta0: 1.556793           # rad (89.20 deg), resting angle
    trigger_accel: 20.455      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t09.csv
    experiment: 1
    load: 1                    # kg
    trial: 9
    release_time: 3.677235     # s after frame 1
    release_frame: 737         # first frame at or after the release
    theta0: 1.588376           # rad (91.01 deg), resting angle
    trigger_accel: 16.748      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_1kg_t10.csv
    experiment: 1
    load: 1                    # kg
    trial: 10
    release_time: 2.822406     # s after frame 1
    release_frame: 566         # first frame at or after the release
    theta0: 1.574316           # rad (90.20 deg), resting angle
    trigger_accel: 19.150      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_2kg_t11.csv
    experiment: 1
    load: 2                    # kg
    trial: 11
    release_time: 4.005511     # s after frame 1
    release_frame: 803         # first frame at or after the release
    theta0: 1.580379           # rad (90.55 deg), resting angle
    trigger_accel: 18.421      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_2kg_t12.csv
    experiment: 1
    load: 2                    # kg
    trial: 12
    release_time: 1.511021     # s after frame 1
    release_frame: 304         # first frame at or after the release
    theta0: 1.574880           # rad (90.23 deg), resting angle
    trigger_accel: 16.278      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_2kg_t13.csv
    experiment: 1
    load: 2                    # kg
    trial: 13
    release_time: 2.381695     # s after frame 1
    release_frame: 478         # first frame at or after the release
    theta0: 1.575886           # rad (90.29 deg), resting angle
    trigger_accel: 19.274      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t14.csv
    experiment: 1
    load: 0                    # kg
    trial: 14
    release_time: 2.167976     # s after frame 1
    release_frame: 435         # first frame at or after the release
    theta0: 1.570496           # rad (89.98 deg), resting angle
    trigger_accel: 21.842      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t15.csv
    experiment: 1
    load: 0                    # kg
    trial: 15
    release_time: 1.022885     # s after frame 1
    release_frame: 206         # first frame at or after the release
    theta0: 1.555277           # rad (89.11 deg), resting angle
    trigger_accel: 18.319      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp1_0kg_t16.csv
    experiment: 1
    load: 0                    # kg
    trial: 16
    release_time: 1.800274     # s after frame 1
    release_frame: 362         # first frame at or after the release
    theta0: 1.577186           # rad (90.37 deg), resting angle
    trigger_accel: 23.058      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t01.csv
    experiment: 2
    load: 0                    # kg
    trial: 1
    release_time: 1.583524     # s after frame 1
    release_frame: 318         # first frame at or after the release
    theta0: 2.632670           # rad (150.84 deg), resting angle
    trigger_accel: 17.754      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t02.csv
    experiment: 2
    load: 0                    # kg
    trial: 2
    release_time: 4.521555     # s after frame 1
    release_frame: 906         # first frame at or after the release
    theta0: 2.628599           # rad (150.61 deg), resting angle
    trigger_accel: 23.422      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t03.csv
    experiment: 2
    load: 0                    # kg
    trial: 3
    release_time: 2.649428     # s after frame 1
    release_frame: 531         # first frame at or after the release
    theta0: 2.621496           # rad (150.20 deg), resting angle
    trigger_accel: 24.113      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t04.csv
    experiment: 2
    load: 0                    # kg
    trial: 4
    release_time: 1.492005     # s after frame 1
    release_frame: 300         # first frame at or after the release
    theta0: 2.616837           # rad (149.93 deg), resting angle
    trigger_accel: 17.689      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t05.csv
    experiment: 2
    load: 0                    # kg
    trial: 5
    release_time: 1.584678     # s after frame 1
    release_frame: 318         # first frame at or after the release
    theta0: 2.623568           # rad (150.32 deg), resting angle
    trigger_accel: 22.844      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t06.csv
    experiment: 2
    load: 1                    # kg
    trial: 6
    release_time: 4.677024     # s after frame 1
    release_frame: 937         # first frame at or after the release
    theta0: 2.595927           # rad (148.74 deg), resting angle
    trigger_accel: 18.907      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t07.csv
    experiment: 2
    load: 1                    # kg
    trial: 7
    release_time: 4.940198     # s after frame 1
    release_frame: 990         # first frame at or after the release
    theta0: 2.635548           # rad (151.01 deg), resting angle
    trigger_accel: 17.486      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t08.csv
    experiment: 2
    load: 1                    # kg
    trial: 8
    release_time: 2.475363     # s after frame 1
    release_frame: 497         # first frame at or after the release
    theta0: 2.591329           # rad (148.47 deg), resting angle
    trigger_accel: 22.191      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t09.csv
    experiment: 2
    load: 1                    # kg
    trial: 9
    release_time: 1.370726     # s after frame 1
    release_frame: 276         # first frame at or after the release
    theta0: 2.627161           # rad (150.53 deg), resting angle
    trigger_accel: 22.263      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_1kg_t10.csv
    experiment: 2
    load: 1                    # kg
    trial: 10
    release_time: 0.795439     # s after frame 1
    release_frame: 161         # first frame at or after the release
    theta0: 2.616797           # rad (149.93 deg), resting angle
    trigger_accel: 24.599      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_2kg_t11.csv
    experiment: 2
    load: 2                    # kg
    trial: 11
    release_time: 3.571234     # s after frame 1
    release_frame: 716         # first frame at or after the release
    theta0: 2.621953           # rad (150.23 deg), resting angle
    trigger_accel: 19.771      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_2kg_t12.csv
    experiment: 2
    load: 2                    # kg
    trial: 12
    release_time: 1.648999     # s after frame 1
    release_frame: 331         # first frame at or after the release
    theta0: 2.603856           # rad (149.19 deg), resting angle
    trigger_accel: 23.978      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_2kg_t13.csv
    experiment: 2
    load: 2                    # kg
    trial: 13
    release_time: 4.645522     # s after frame 1
    release_frame: 931         # first frame at or after the release
    theta0: 2.623667           # rad (150.33 deg), resting angle
    trigger_accel: 15.247      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t14.csv
    experiment: 2
    load: 0                    # kg
    trial: 14
    release_time: 2.967780     # s after frame 1
    release_frame: 595         # first frame at or after the release
    theta0: 2.604227           # rad (149.21 deg), resting angle
    trigger_accel: 21.096      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t15.csv
    experiment: 2
    load: 0                    # kg
    trial: 15
    release_time: 2.770217     # s after frame 1
    release_frame: 556         # first frame at or after the release
    theta0: 2.593708           # rad (148.61 deg), resting angle
    trigger_accel: 18.920      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp2_0kg_t16.csv
    experiment: 2
    load: 0                    # kg
    trial: 16
    release_time: 4.025392     # s after frame 1
    release_frame: 807         # first frame at or after the release
    theta0: 2.636763           # rad (151.08 deg), resting angle
    trigger_accel: 20.569      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t01.csv
    experiment: 3
    load: 0                    # kg
    trial: 1
    release_time: 2.985462     # s after frame 1
    release_frame: 599         # first frame at or after the release
    theta0: 0.769878           # rad (44.11 deg), resting angle
    trigger_accel: 16.383      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t02.csv
    experiment: 3
    load: 0                    # kg
    trial: 2
    release_time: 4.939552     # s after frame 1
    release_frame: 989         # first frame at or after the release
    theta0: 0.783193           # rad (44.87 deg), resting angle
    trigger_accel: 24.603      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t03.csv
    experiment: 3
    load: 0                    # kg
    trial: 3
    release_time: 1.900415     # s after frame 1
    release_frame: 382         # first frame at or after the release
    theta0: 0.777685           # rad (44.56 deg), resting angle
    trigger_accel: 21.213      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t04.csv
    experiment: 3
    load: 0                    # kg
    trial: 4
    release_time: 1.487905     # s after frame 1
    release_frame: 299         # first frame at or after the release
    theta0: 0.789278           # rad (45.22 deg), resting angle
    trigger_accel: 20.066      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t05.csv
    experiment: 3
    load: 0                    # kg
    trial: 5
    release_time: 3.601921     # s after frame 1
    release_frame: 722         # first frame at or after the release
    theta0: 0.789388           # rad (45.23 deg), resting angle
    trigger_accel: 18.294      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t06.csv
    experiment: 3
    load: 1                    # kg
    trial: 6
    release_time: 2.815727     # s after frame 1
    release_frame: 565         # first frame at or after the release
    theta0: 0.797485           # rad (45.69 deg), resting angle
    trigger_accel: 19.133      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t07.csv
    experiment: 3
    load: 1                    # kg
    trial: 7
    release_time: 4.276231     # s after frame 1
    release_frame: 857         # first frame at or after the release
    theta0: 0.788636           # rad (45.19 deg), resting angle
    trigger_accel: 15.893      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t08.csv
    experiment: 3
    load: 1                    # kg
    trial: 8
    release_time: 3.102828     # s after frame 1
    release_frame: 622         # first frame at or after the release
    theta0: 0.777054           # rad (44.52 deg), resting angle
    trigger_accel: 23.265      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t09.csv
    experiment: 3
    load: 1                    # kg
    trial: 9
    release_time: 1.664927     # s after frame 1
    release_frame: 334         # first frame at or after the release
    theta0: 0.773112           # rad (44.30 deg), resting angle
    trigger_accel: 16.120      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_1kg_t10.csv
    experiment: 3
    load: 1                    # kg
    trial: 10
    release_time: 1.386616     # s after frame 1
    release_frame: 279         # first frame at or after the release
    theta0: 0.786057           # rad (45.04 deg), resting angle
    trigger_accel: 16.191      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_2kg_t11.csv
    experiment: 3
    load: 2                    # kg
    trial: 11
    release_time: 3.321280     # s after frame 1
    release_frame: 666         # first frame at or after the release
    theta0: 0.787336           # rad (45.11 deg), resting angle
    trigger_accel: 24.961      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_2kg_t12.csv
    experiment: 3
    load: 2                    # kg
    trial: 12
    release_time: 1.957034     # s after frame 1
    release_frame: 393         # first frame at or after the release
    theta0: 0.787930           # rad (45.15 deg), resting angle
    trigger_accel: 22.618      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_2kg_t13.csv
    experiment: 3
    load: 2                    # kg
    trial: 13
    release_time: 1.227750     # s after frame 1
    release_frame: 247         # first frame at or after the release
    theta0: 0.790134           # rad (45.27 deg), resting angle
    trigger_accel: 17.260      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t14.csv
    experiment: 3
    load: 0                    # kg
    trial: 14
    release_time: 0.941072     # s after frame 1
    release_frame: 190         # first frame at or after the release
    theta0: 0.782399           # rad (44.83 deg), resting angle
    trigger_accel: 17.534      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t15.csv
    experiment: 3
    load: 0                    # kg
    trial: 15
    release_time: 2.579361     # s after frame 1
    release_frame: 517         # first frame at or after the release
    theta0: 0.788308           # rad (45.17 deg), resting angle
    trigger_accel: 21.938      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
  - file: exp3_0kg_t16.csv
    experiment: 3
    load: 0                    # kg
    trial: 16
    release_time: 2.728967     # s after frame 1
    release_frame: 547         # first frame at or after the release
    theta0: 0.789179           # rad (45.22 deg), resting angle
    trigger_accel: 16.005      # m/s^2, trigger block
    not_relaxed: false
    gaps: []
