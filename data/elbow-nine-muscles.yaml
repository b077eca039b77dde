# README: data/elbow-nine-muscles.md (sources, licence and attribution, frames and sign conventions).
# Nine-muscle elbow model data for Wojnicz & Wittbrodt, "Analysis of muscles' behaviour. Part II".
# Point coordinates and muscle parameters copied (as facts) from Holzbaur-derived OpenSim models, see meta.sources and README.md.
# MTU lengths, moment arms and segment inertia about the elbow axis computed for this file.
# Attribution: arm26 by The OpenSim Development Team (Reinbolt, Seth, Habib, Hamner), adapted from a model by Kate Holzbaur; CC BY 3.0.
# Cite Holzbaur KRS, Murray WM, Delp SL (2005) Ann Biomed Eng 33:829-840 and, for ECRL/BRD/PT, Saul KR et al. (2015) CMBBE 18:1445-1458.
meta:
  title: Nine-muscle elbow model data (Wojnicz & Wittbrodt, Analysis of muscles' behaviour Part II) from Holzbaur-derived OpenSim models
  units: 'SI: metres, newtons, radians (degrees where a key ends in _deg), kilograms, kg m^2'
  sources:
  - repo: opensim-org/opensim-models
    path: Models/Arm26/arm26.osim
    commit: 84b487c4e3245359a64381e01f01b9cf4772d457
    role: TRIlong, TRIlat, TRImed, BIClong, BICshort, BRA (points and parameters); elbow joint; forearm+hand inertia
    credits: The OpenSim Development Team (Reinbolt, J; Seth, A; Habib, A; Hamner, S) adapted from a model originally created by Kate Holzbaur (11/22/04)
    licence: CC BY 3.0 (stated in the model file)
    publication: Holzbaur KRS, Murray WM, Delp SL (2005) Ann Biomed Eng 33:829-840
  - repo: stanfordnmbl/osim-rl
    path: osim/models/MoBL_ARMS_J.osim
    commit: 53052f5cd953b08624655ab71709b5ba2b6531b1
    role: ECRL, BRD, PT (points and parameters); radioulnar and wrist offsets; alternative BRA and BIC points; MoBL inertias
    credits: Katherine R. Saul, Wendy M. Murray, Craig M. Goehler, Melissa Daly, Meghan E. Vidt, Dustin L. Crouch (MoBL-ARMS Upper Limb Model, built on Holzbaur et al. 2005)
    licence: not stated in the model file (MoBL-ARMS model from SimTK, copied into osim-rl); numbers used as facts with attribution
    publication: Saul KR et al. (2015) Comput Methods Biomech Biomed Engin 18(13):1445-1458
  - repo: anmuller/CusToM
    path: Functions/Models/Muscles/ArmMuscles.m
    commit: 416d707494870279d56c9d82aafe82ba9f751e6e
    role: 'cross-check only: Holzbaur-2005 Fmax of BRD, ECRL, PT'
    licence: GPL-3.0 toolbox; only numbers taken, no code
  holzbaur2005_full_model: The complete Holzbaur 2005 upper-limb OpenSim file (Stanford VA upper limb model) was not found in the searchable GitHub index. ECRL, BRD and PT therefore come from MoBL-ARMS, which keeps the Holzbaur
    geometry (humerus points identical to arm26 where both exist) but has its own Fmax values.
conventions:
  moment_arm_sign: r(q) = -dL/dq in m/rad (central difference); positive = elbow flexor, negative = extensor
  paths: 'straight lines through the listed points in order: origin, via points, insertion. Source wrap objects are ignored in the main numbers; see computed.wrap_check and the pass-through flags'
  elbow_flexion: q = 0 at full extension, positive = flexion (arm26 r_elbow_flex / MoBL elbow_flexion; model range 0 to 2.26893 rad = 130 deg)
  forearm_rotation: pronation/supination fixed at pro_sup = 0 (the model neutral); wrist fixed at flexion = deviation = 0
  shoulder: 'shoulder elevation 0 (arm hanging along the trunk, arm26 r_shoulder_elev = 0): scapular points (arm26 body base) are expressed in the humerus frame for that posture only'
  side: right arm (OpenSim). For a left arm negate the z coordinates and the z component of the axis.
frames:
  humerus_elbow:
    description: 'Holzbaur/arm26 humerus frame translated to the elbow joint centre; axes parallel to the humerus body frame: x anterior, y superior (along the shaft towards the shoulder), z lateral (right arm), anatomical
      posture'
    elbow_centre_in_humerus_body_frame_m: [0.0061, -0.2904, -0.0123]
    humeral_head_centre_in_this_frame_m: [-0.0061, 0.2904, 0.0123]
    relation: p_humerus_body = p_humerus_elbow + elbow_centre_in_humerus_body_frame
  forearm:
    description: Holzbaur ulna body frame (= arm26 r_ulna_radius_hand, one rigid ulna + radius + hand); origin at the elbow joint centre; coincides with humerus_elbow at q = 0
    radius_to_forearm: p_forearm = p_radius + [0.0004, -0.011503, 0.019999] (radioulnar joint location in the ulna; at pro_sup = 0 the rotation about the pro_sup axis [-0.01716099, 0.99266564, -0.11966796] is the identity)
    hand_to_forearm: p_forearm = p_hand + [0.022392, -0.268557, 0.047326] (= radius->proximal_row [0.018, -0.242, 0.025] + proximal_row->hand [0.003992, -0.015054, 0.002327] + radius offset; all wrist rotations are 0 at wrist
      0/0)
  flexion_axis:
    unit_vector: [0.0494, 0.0366, 0.998108]
    source_axis: [0.04940001, 0.03660001, 0.99810825]
    through: the elbow centre (origin of both frames)
    note: same components in both frames; about 3.5 deg from the pure medio-lateral z axis
  forearm_to_humerus:
    formula: p_humerus_elbow = R(k, q) p_forearm with R(k, q) = cos(q) I + (1 - cos(q)) k k^T + sin(q) [k]x (Rodrigues; [k]x = cross-product matrix of k)
    R_at_90deg:
    - [0.00244, -0.9963, 0.085907]
    - [0.999916, 0.00134, -0.012869]
    - [0.012707, 0.085931, 0.99622]
    to_humerus_body: add elbow_centre_in_humerus_body_frame
  seed_paper_axes:
    note: 'Wojnicz & Wittbrodt XYZ, origin O at the elbow centre: X anterior->posterior, Y medial->lateral, Z caudal->cranial. For a right arm hanging vertically (abduction beta = 0): X = -x, Y = +z, Z = +y (proper rotation).
      Their alpha then equals q; they take Y as the hinge axis, here the axis is k (nearly +Y).'
moment_arm_summary_mm:
  flexion_deg: [0, 45, 90, 130]
  note: main = straight lines (the numbers in each muscle entry); other rows are checks
  TRIlat:
    moment_arm_mm: [-20.1, -23.0, -16.2, -7.6]
    with_wrap_check_mm: [-20.1, -23.0, -19.9, -19.4]
  TRIlong:
    moment_arm_mm: [-20.1, -23.0, -16.2, -7.6]
    with_wrap_check_mm: [-20.1, -23.0, -19.9, -19.4]
  TRImed:
    moment_arm_mm: [-20.1, -23.0, -16.2, -7.6]
    with_wrap_check_mm: [-20.1, -23.0, -19.9, -19.4]
  ECRL:
    moment_arm_mm: [-6.9, 13.3, 28.6, 31.0]
  BRD:
    moment_arm_mm: [3.1, 45.3, 78.6, 89.5]
    with_wrap_check_mm: [13.8, 45.3, 78.6, 89.5]
  PT:
    moment_arm_mm: [1.9, 9.6, 14.5, 13.0]
  BRA:
    moment_arm_mm: [-2.6, 12.4, 22.7, 22.3]
    with_wrap_check_mm: [15.1, 12.4, 22.7, 22.3]
    alternative_MoBL_conditional_points_mm: [10.0, 13.1, 22.7, 22.3]
  BIClong:
    moment_arm_mm: [9.4, 34.0, 48.8, 40.3]
    with_wrap_check_mm: [12.2, 34.0, 48.8, 40.3]
    crosscheck_MoBL_insertion_mm: [6.7, 30.8, 45.8, 39.8]
  BICshort:
    moment_arm_mm: [9.4, 34.0, 48.8, 40.3]
    with_wrap_check_mm: [12.2, 34.0, 48.8, 40.3]
    crosscheck_MoBL_insertion_mm: [6.7, 30.8, 45.8, 39.8]
  checks:
    signs: 'flexors (BIClong, BICshort, BRA, BRD, PT, ECRL) positive from 45 deg on and triceps heads negative at all angles; at 0 deg BRA (-2.6 mm) and ECRL (-6.9 mm) come out slightly negative and BIC/BRD/PT near zero only because the straight lines ignore the elbow wrap objects (with the wrap checks BRA +15 mm, BIC +12 mm, BRD +14 mm)'
    biceps_90deg: 48.8 mm (arm26 insertion) / 45.8 mm (MoBL insertion); upper end of the expected 30-50 mm
    triceps: -20 to -23 mm up to 90 deg; at 130 deg the straight line drops to -7.6 mm, with the TRI cylinder wrap it stays at -19.4 mm (expected about -20 mm)
    brachioradialis_90deg: 78.6 mm, above the 50-70 mm quoted in the brief (the path runs to a mid-radius via point in neutral forearm rotation); 45 mm at 45 deg
    brachialis_90deg: 22.7 mm (expected about 20-25 mm)
    pronator_teres_90deg: 14.5 mm
    ECRL_90deg: 28.6 mm
muscles:
- name: TRIlat
  seed_index: 1
  seed_label: AE
  latin_name: caput laterale musculi tricipitis brachii
  action: extensor
  source:
    repo: opensim-org/opensim-models
    path: Models/Arm26/arm26.osim
    commit: 84b487c4e3245359a64381e01f01b9cf4772d457
  origin:
    name: TRIlat-P1
    body: humerus
    frame: humerus_elbow
    point_m: [-0.01209, 0.16394, 0.01658]
    source_point_m: [-0.00599, -0.12646, 0.00428]
  via_points:
  - name: TRIlat-P2
    body: humerus
    frame: humerus_elbow
    point_m: [-0.02954, 0.14512, 0.02158]
    source_point_m: [-0.02344, -0.14528, 0.00928]
  - name: TRIlat-P3
    body: humerus
    frame: humerus_elbow
    point_m: [-0.03794, 0.06403, 0.00013]
    source_point_m: [-0.03184, -0.22637, -0.01217]
  - name: TRIlat-P4
    body: humerus
    frame: humerus_elbow
    point_m: [-0.02353, 0.02283, 0.00022]
    source_point_m: [-0.01743, -0.26757, -0.01208]
  insertion:
    name: TRIlat-P5
    body: ulna
    frame: forearm
    point_m: [-0.0219, 0.01046, -0.00078]
    source_point_m: [-0.0219, 0.01046, -0.00078]
  source_wrap_objects_ignored_in_main_numbers:
  - TRI (cylinder on humerus, radius 0.016 m)
  max_isometric_force_N: 624.3
  optimal_fiber_length_m: 0.1138
  tendon_slack_length_m: 0.098
  pennation_angle_rad: 0.15707963
  pennation_angle_deg: 9.0
  computed:
    flexion_deg: [0, 45, 90, 130]
    mtu_length_m: [0.16661, 0.18498, 0.20065, 0.20904]
    moment_arm_m: [-0.0201, -0.02302, -0.01619, -0.00757]
    straight_line_passes_through_own_elbow_wrap_object: see wrap_check (TRI cylinder)
    wrap_check:
      wrap_object: 'TRI cylinder (arm26 humerus: centre [0.0028,-0.2919,-0.0069], xyz rot [-0.14015,-0.00628319,0.154985], radius 0.016)'
      segment: TRIlat-P4 -> TRIlat-P5
      method: 'own approximation: shortest helical path over an infinite cylinder (not the OpenSim algorithm, quadrant limits ignored)'
      mtu_length_m: [0.16661, 0.18498, 0.20126, 0.21509]
      moment_arm_m: [-0.0201, -0.02302, -0.01995, -0.01941]
      wrap_engaged: [false, false, true, true]
  parameter_set: arm26 = Holzbaur 2005 values
- name: TRIlong
  seed_index: 2
  seed_label: AB
  latin_name: caput longum musculi tricipitis brachii
  action: extensor (also crosses the shoulder)
  source:
    repo: opensim-org/opensim-models
    path: Models/Arm26/arm26.osim
    commit: 84b487c4e3245359a64381e01f01b9cf4772d457
  origin:
    name: TRIlong-P1
    body: scapula (arm26 body "base", fixed to the thorax)
    frame: humerus_elbow
    point_m: [-0.042205, 0.28367, -0.01047]
    source_point_m: [-0.05365, -0.01373, 0.14723]
  via_points:
  - name: TRIlong-P2
    body: humerus
    frame: humerus_elbow
    point_m: [-0.03324, 0.17599, 0.00566]
    source_point_m: [-0.02714, -0.11441, -0.00664]
  - name: TRIlong-P3
    body: humerus
    frame: humerus_elbow
    point_m: [-0.03794, 0.06403, 0.00013]
    source_point_m: [-0.03184, -0.22637, -0.01217]
  - name: TRIlong-P4
    body: humerus
    frame: humerus_elbow
    point_m: [-0.02353, 0.02283, 0.00022]
    source_point_m: [-0.01743, -0.26757, -0.01208]
  insertion:
    name: TRIlong-P5
    body: ulna
    frame: forearm
    point_m: [-0.0219, 0.01046, -0.00078]
    source_point_m: [-0.0219, 0.01046, -0.00078]
  source_wrap_objects_ignored_in_main_numbers:
  - TRI (cylinder on humerus)
  - TRIlonghh (ellipsoid at the humeral head)
  - TRIlongglen (cylinder on base/scapula)
  max_isometric_force_N: 798.52
  optimal_fiber_length_m: 0.134
  tendon_slack_length_m: 0.143
  pennation_angle_rad: 0.20943951
  pennation_angle_deg: 12.0
  computed:
    flexion_deg: [0, 45, 90, 130]
    mtu_length_m: [0.27761, 0.29598, 0.31165, 0.32003]
    moment_arm_m: [-0.0201, -0.02302, -0.01619, -0.00757]
    straight_line_passes_through_own_elbow_wrap_object: see wrap_check (TRI cylinder)
    wrap_check:
      wrap_object: 'TRI cylinder (arm26 humerus: centre [0.0028,-0.2919,-0.0069], xyz rot [-0.14015,-0.00628319,0.154985], radius 0.016)'
      segment: TRIlong-P4 -> TRIlong-P5
      method: 'own approximation: shortest helical path over an infinite cylinder (not the OpenSim algorithm, quadrant limits ignored)'
      mtu_length_m: [0.27761, 0.29598, 0.31226, 0.32609]
      moment_arm_m: [-0.0201, -0.02302, -0.01995, -0.01941]
      wrap_engaged: [false, false, true, true]
  parameter_set: arm26 = Holzbaur 2005 values
- name: TRImed
  seed_index: 3
  seed_label: AG
  latin_name: caput mediale musculi tricipitis brachii
  action: extensor
  source:
    repo: opensim-org/opensim-models
    path: Models/Arm26/arm26.osim
    commit: 84b487c4e3245359a64381e01f01b9cf4772d457
  origin:
    name: TRImed-P1
    body: humerus
    frame: humerus_elbow
    point_m: [-0.01448, 0.15345, 0.00324]
    source_point_m: [-0.00838, -0.13695, -0.00906]
  via_points:
  - name: TRImed-P2
    body: humerus
    frame: humerus_elbow
    point_m: [-0.03211, 0.13901, 0.0015]
    source_point_m: [-0.02601, -0.15139, -0.0108]
  - name: TRImed-P3
    body: humerus
    frame: humerus_elbow
    point_m: [-0.03794, 0.06403, 0.00013]
    source_point_m: [-0.03184, -0.22637, -0.01217]
  - name: TRImed-P4
    body: humerus
    frame: humerus_elbow
    point_m: [-0.02353, 0.02283, 0.00022]
    source_point_m: [-0.01743, -0.26757, -0.01208]
  insertion:
    name: TRImed-P5
    body: ulna
    frame: forearm
    point_m: [-0.0219, 0.01046, -0.00078]
    source_point_m: [-0.0219, 0.01046, -0.00078]
  source_wrap_objects_ignored_in_main_numbers:
  - TRI (cylinder on humerus)
  max_isometric_force_N: 624.3
  optimal_fiber_length_m: 0.1138
  tendon_slack_length_m: 0.0908
  pennation_angle_rad: 0.15707963
  pennation_angle_deg: 9.0
  computed:
    flexion_deg: [0, 45, 90, 130]
    mtu_length_m: [0.15424, 0.17261, 0.18828, 0.19666]
    moment_arm_m: [-0.0201, -0.02302, -0.01619, -0.00757]
    straight_line_passes_through_own_elbow_wrap_object: see wrap_check (TRI cylinder)
    wrap_check:
      wrap_object: 'TRI cylinder (arm26 humerus: centre [0.0028,-0.2919,-0.0069], xyz rot [-0.14015,-0.00628319,0.154985], radius 0.016)'
      segment: TRImed-P4 -> TRImed-P5
      method: 'own approximation: shortest helical path over an infinite cylinder (not the OpenSim algorithm, quadrant limits ignored)'
      mtu_length_m: [0.15424, 0.17261, 0.18889, 0.20272]
      moment_arm_m: [-0.0201, -0.02302, -0.01995, -0.01941]
      wrap_engaged: [false, false, true, true]
  parameter_set: arm26 = Holzbaur 2005 values
- name: ECRL
  seed_index: 4
  seed_label: KN
  latin_name: musculus extensor carpi radialis longus
  action: wrist extensor; elbow flexor once flexed
  source:
    repo: stanfordnmbl/osim-rl
    path: osim/models/MoBL_ARMS_J.osim
    commit: 53052f5cd953b08624655ab71709b5ba2b6531b1
  origin:
    name: ECRL-P1
    body: humerus
    frame: humerus_elbow
    point_m: [-0.0134, 0.0295, 0.0214]
    source_point_m: [-0.0073, -0.2609, 0.0091]
  via_points:
  - name: ECRL-P2
    body: radius
    frame: forearm
    point_m: [0.03235, -0.146133, 0.047789]
    source_point_m: [0.03195, -0.13463, 0.02779]
    transform_note: 'radius point moved to the forearm (ulna) frame at pro_sup = 0: + [0.0004, -0.011503, 0.019999]'
  - name: ECRL-P3
    body: radius
    frame: forearm
    point_m: [0.04283, -0.248343, 0.056199]
    source_point_m: [0.04243, -0.23684, 0.0362]
    transform_note: 'radius point moved to the forearm (ulna) frame at pro_sup = 0: + [0.0004, -0.011503, 0.019999]'
  insertion:
    name: ECRL-P4
    body: hand (base of 2nd metacarpal)
    frame: forearm
    point_m: [0.039562, -0.289777, 0.053156]
    source_point_m: [0.01717, -0.02122, 0.00583]
    transform_note: 'hand point moved to the forearm frame with wrist at 0/0 and pro_sup = 0: + [0.022392, -0.268557, 0.047326]'
  source_wrap_objects_ignored_in_main_numbers:
  - Elbow_PT_ECRL (ellipsoid on humerus)
  - ECRL (torus on proximal_row, at the wrist)
  max_isometric_force_N: 337.3
  optimal_fiber_length_m: 0.081
  tendon_slack_length_m: 0.244
  pennation_angle_rad: 0.0
  pennation_angle_deg: 0.0
  computed:
    flexion_deg: [0, 45, 90, 130]
    mtu_length_m: [0.32817, 0.32559, 0.30856, 0.28695]
    moment_arm_m: [-0.00695, 0.01331, 0.02857, 0.03097]
    straight_line_passes_through_own_elbow_wrap_object:
      wrap_object: Elbow_PT_ECRL (MoBL humerus ellipsoid)
      at_flexion_deg: [0, 45]
      meaning: at these angles the source model would wrap the path over the object, so the straight-line length/moment arm there is not what OpenSim gives
  parameter_set: MoBL-ARMS (Saul et al. 2015); geometry is the Holzbaur 2005 geometry
  holzbaur2005_max_isometric_force_N_crosscheck:
    value: 304.9
    source:
      repo: anmuller/CusToM
      path: Functions/Models/Muscles/ArmMuscles.m
      commit: 416d707494870279d56c9d82aafe82ba9f751e6e
    note: Fmax attributed to Holzbaur et al. 2005 by a third-party toolbox (GPL); differs from the MoBL value above. Holzbaur-2005 optimal fibre / tendon slack lengths for this muscle were not found; the MoBL values are given.
- name: BRD
  seed_index: 5
  seed_label: IM
  latin_name: musculus brachioradialis
  action: flexor
  source:
    repo: stanfordnmbl/osim-rl
    path: osim/models/MoBL_ARMS_J.osim
    commit: 53052f5cd953b08624655ab71709b5ba2b6531b1
  origin:
    name: BRD-P1
    body: humerus
    frame: humerus_elbow
    point_m: [-0.0159, 0.09077, 0.01453]
    source_point_m: [-0.0098, -0.19963, 0.00223]
  via_points:
  - name: BRD-P2
    body: radius
    frame: forearm
    point_m: [0.03617, -0.138923, 0.043149]
    source_point_m: [0.03577, -0.12742, 0.02315]
    transform_note: 'radius point moved to the forearm (ulna) frame at pro_sup = 0: + [0.0004, -0.011503, 0.019999]'
  insertion:
    name: BRD-P3
    body: radius
    frame: forearm
    point_m: [0.0423, -0.232503, 0.042399]
    source_point_m: [0.0419, -0.221, 0.0224]
    transform_note: 'radius point moved to the forearm (ulna) frame at pro_sup = 0: + [0.0004, -0.011503, 0.019999]'
  source_wrap_objects_ignored_in_main_numbers:
  - Elbow_BIC_BRD (ellipsoid on humerus)
  max_isometric_force_N: 276.0
  optimal_fiber_length_m: 0.1726
  tendon_slack_length_m: 0.133
  pennation_angle_rad: 0.0
  pennation_angle_deg: 0.0
  computed:
    flexion_deg: [0, 45, 90, 130]
    mtu_length_m: [0.33104, 0.31172, 0.26215, 0.20184]
    moment_arm_m: [0.0031, 0.04533, 0.07861, 0.08946]
    straight_line_passes_through_own_elbow_wrap_object:
      wrap_object: Elbow_BIC_BRD (MoBL humerus ellipsoid)
      at_flexion_deg: [0]
      meaning: at these angles the source model would wrap the path over the object, so the straight-line length/moment arm there is not what OpenSim gives
    wrap_check:
      wrap_object: 'Elbow_BIC_BRD ellipsoid (MoBL humerus: centre [0.0019,-0.289,-0.014], xyz rot [-0.128631,0.137532,0.0307178], radii [0.015,0.015,0.1]) approximated as a cylinder of radius 0.015 along its long axis'
      segment: BRD-P1 -> BRD-P2
      method: 'own approximation: shortest helical path over an infinite cylinder (not the OpenSim algorithm, quadrant limits ignored)'
      mtu_length_m: [0.33216, 0.31172, 0.26215, 0.20184]
      moment_arm_m: [0.01379, 0.04533, 0.07861, 0.08946]
      wrap_engaged: [true, false, false, false]
  parameter_set: MoBL-ARMS (Saul et al. 2015); geometry is the Holzbaur 2005 geometry
  holzbaur2005_max_isometric_force_N_crosscheck:
    value: 261.3
    source:
      repo: anmuller/CusToM
      path: Functions/Models/Muscles/ArmMuscles.m
      commit: 416d707494870279d56c9d82aafe82ba9f751e6e
    note: Fmax attributed to Holzbaur et al. 2005 by a third-party toolbox (GPL); differs from the MoBL value above. Holzbaur-2005 optimal fibre / tendon slack lengths for this muscle were not found; the MoBL values are given.
- name: PT
  seed_index: 6
  seed_label: RS
  latin_name: musculus pronator teres
  action: pronator; weak elbow flexor
  source:
    repo: stanfordnmbl/osim-rl
    path: osim/models/MoBL_ARMS_J.osim
    commit: 53052f5cd953b08624655ab71709b5ba2b6531b1
  origin:
    name: PT-P1
    body: humerus
    frame: humerus_elbow
    point_m: [-0.0025, 0.0145, -0.0242]
    source_point_m: [0.0036, -0.2759, -0.0365]
  via_points:
  - name: PT-P2
    body: ulna
    frame: forearm
    point_m: [0.00846, -0.03373, -0.01432]
    source_point_m: [0.00846, -0.03373, -0.01432]
  - name: PT-P3
    body: ulna
    frame: forearm
    point_m: [0.01219, -0.06516, -0.00219]
    source_point_m: [0.01219, -0.06516, -0.00219]
    note: MovingPathPoint in the source (ulna); coordinates vary linearly with pro_sup (x 0.01884->0.00554, y -0.06086->-0.06946, z 0.00506->-0.00944 over pro_sup -pi/2..+pi/2); value at pro_sup = 0
  - name: PT-P4
    body: radius
    frame: forearm
    point_m: [0.024, -0.104903, 0.029399]
    source_point_m: [0.0236, -0.0934, 0.0094]
    note: ConditionalPathPoint in the source (radius), active for pro_sup in [-1.5708, 0.509636] rad, hence active at pro_sup = 0
    transform_note: 'radius point moved to the forearm (ulna) frame at pro_sup = 0: + [0.0004, -0.011503, 0.019999]'
  insertion:
    name: PT-P5
    body: radius
    frame: forearm
    point_m: [0.0258, -0.120303, 0.039799]
    source_point_m: [0.0254, -0.1088, 0.0198]
    transform_note: 'radius point moved to the forearm (ulna) frame at pro_sup = 0: + [0.0004, -0.011503, 0.019999]'
  source_wrap_objects_ignored_in_main_numbers:
  - Elbow_PT_ECRL (ellipsoid on humerus)
  max_isometric_force_N: 557.2
  optimal_fiber_length_m: 0.0492
  tendon_slack_length_m: 0.098
  pennation_angle_rad: 0.17453293
  pennation_angle_deg: 10.0
  computed:
    flexion_deg: [0, 45, 90, 130]
    mtu_length_m: [0.15513, 0.15051, 0.14079, 0.13072]
    moment_arm_m: [0.00194, 0.00957, 0.01447, 0.01297]
    straight_line_passes_through_own_elbow_wrap_object:
      wrap_object: Elbow_PT_ECRL (MoBL humerus ellipsoid)
      at_flexion_deg: [0, 45]
      meaning: at these angles the source model would wrap the path over the object, so the straight-line length/moment arm there is not what OpenSim gives
  parameter_set: MoBL-ARMS (Saul et al. 2015); geometry is the Holzbaur 2005 geometry
  holzbaur2005_max_isometric_force_N_crosscheck:
    value: 566.2
    source:
      repo: anmuller/CusToM
      path: Functions/Models/Muscles/ArmMuscles.m
      commit: 416d707494870279d56c9d82aafe82ba9f751e6e
    note: Fmax attributed to Holzbaur et al. 2005 by a third-party toolbox (GPL); differs from the MoBL value above. Holzbaur-2005 optimal fibre / tendon slack lengths for this muscle were not found; the MoBL values are given.
- name: BRA
  seed_index: 7
  seed_label: OP
  latin_name: musculus brachialis
  action: flexor
  source:
    repo: opensim-org/opensim-models
    path: Models/Arm26/arm26.osim
    commit: 84b487c4e3245359a64381e01f01b9cf4772d457
  origin:
    name: BRA-P1
    body: humerus
    frame: humerus_elbow
    point_m: [0.0007, 0.1165, 0.0087]
    source_point_m: [0.0068, -0.1739, -0.0036]
  via_points: []
  insertion:
    name: BRA-P2
    body: ulna
    frame: forearm
    point_m: [-0.0032, -0.0239, 0.0009]
    source_point_m: [-0.0032, -0.0239, 0.0009]
  source_wrap_objects_ignored_in_main_numbers:
  - TRI (cylinder on humerus)
  max_isometric_force_N: 987.26
  optimal_fiber_length_m: 0.0858
  tendon_slack_length_m: 0.0535
  pennation_angle_rad: 0.0
  pennation_angle_deg: 0.0
  computed:
    flexion_deg: [0, 45, 90, 130]
    mtu_length_m: [0.14067, 0.13669, 0.12237, 0.10597]
    moment_arm_m: [-0.00263, 0.01245, 0.02269, 0.02232]
    straight_line_passes_through_own_elbow_wrap_object: see wrap_check (TRI cylinder)
    wrap_check:
      wrap_object: 'TRI cylinder (arm26 humerus: centre [0.0028,-0.2919,-0.0069], xyz rot [-0.14015,-0.00628319,0.154985], radius 0.016)'
      segment: BRA-P1 -> BRA-P2
      method: 'own approximation: shortest helical path over an infinite cylinder (not the OpenSim algorithm, quadrant limits ignored)'
      mtu_length_m: [0.14733, 0.13669, 0.12237, 0.10597]
      moment_arm_m: [0.01506, 0.01245, 0.02269, 0.02232]
      wrap_engaged: [true, false, false, false]
  parameter_set: arm26 = Holzbaur 2005 values
  alternative_path_MoBL_conditional_via_points:
    source:
      repo: stanfordnmbl/osim-rl
      path: osim/models/MoBL_ARMS_J.osim
      commit: 53052f5cd953b08624655ab71709b5ba2b6531b1
    note: 'MoBL-ARMS (same Holzbaur-derived geometry) has, instead of the TRI wrap, two ConditionalPathPoints active for elbow_flexion in [0, 0.813149] rad (0-46.6 deg); its BRA-P1/BRA-P4 equal arm26 BRA-P1/BRA-P2. MoBL BRA
      parameters: Fmax 1177.37 N, lopt 0.0858 m, lts 0.0535 m, pennation 0. Recommended for a straight-line model, because the arm26 straight line gives a (wrong) small extensor moment arm at full extension.'
    points:
    - name: BRA-P2
      body: humerus
      frame: humerus_elbow
      point_m: [0.01284, 0.00481, 0.00125]
      source_point_m: [0.01894, -0.28559, -0.01105]
      active_flexion_rad: [0, 0.813149]
    - name: BRA-P3
      body: ulna
      frame: forearm
      point_m: [0.00498, -0.01463, 0.00128]
      source_point_m: [0.00498, -0.01463, 0.00128]
      active_flexion_rad: [0, 0.813149]
    computed:
      flexion_deg: [0, 45, 90, 130]
      mtu_length_m: [0.14593, 0.13671, 0.12237, 0.10597]
      moment_arm_m: [0.01004, 0.01309, 0.02269, 0.02232]
      note: at 45 deg the conditional points are active (45 < 46.6)
- name: BIClong
  seed_index: 8
  seed_label: HC
  latin_name: caput longum musculi bicipitis brachii
  action: flexor (also crosses the shoulder; supinator)
  source:
    repo: opensim-org/opensim-models
    path: Models/Arm26/arm26.osim
    commit: 84b487c4e3245359a64381e01f01b9cf4772d457
  origin:
    name: BIClong-P1
    body: scapula (arm26 body "base", fixed to the thorax)
    frame: humerus_elbow
    point_m: [-0.02779, 0.30087, -0.00975]
    source_point_m: [-0.039235, 0.00347, 0.14795]
  via_points:
  - name: BIClong-P2
    body: scapula (arm26 body "base", fixed to the thorax)
    frame: humerus_elbow
    point_m: [-0.0175, 0.31131, -0.00131]
    source_point_m: [-0.028945, 0.01391, 0.15639]
  - name: BIClong-P3
    body: humerus
    frame: humerus_elbow
    point_m: [0.01521, 0.30833, 0.02258]
    source_point_m: [0.02131, 0.01793, 0.01028]
  - name: BIClong-P4
    body: humerus
    frame: humerus_elbow
    point_m: [0.01768, 0.28529, 0.02431]
    source_point_m: [0.02378, -0.00511, 0.01201]
  - name: BIClong-P5
    body: humerus
    frame: humerus_elbow
    point_m: [0.00735, 0.26213, 0.01366]
    source_point_m: [0.01345, -0.02827, 0.00136]
  - name: BIClong-P6
    body: humerus
    frame: humerus_elbow
    point_m: [0.00458, 0.21304, 0.01065]
    source_point_m: [0.01068, -0.07736, -0.00165]
  - name: BIClong-P7
    body: humerus
    frame: humerus_elbow
    point_m: [0.01093, 0.16915, 0.01254]
    source_point_m: [0.01703, -0.12125, 0.00024]
  - name: BIClong-P8
    body: humerus
    frame: humerus_elbow
    point_m: [0.0167, 0.115, 0.006]
    source_point_m: [0.0228, -0.1754, -0.0063]
  insertion:
    name: BIClong-P9
    body: ulna
    frame: forearm
    point_m: [0.00751, -0.04839, 0.02179]
    source_point_m: [0.00751, -0.04839, 0.02179]
    note: arm26 puts the radial-tuberosity insertion on its single forearm body. MoBL-ARMS (Holzbaur-derived) instead uses a pro_sup-dependent MovingPathPoint on the radius ([0.00272316,-0.035,-0.0135667] at pro_sup 0) and
      the radius point [-0.002,-0.0375,-0.002]; in the forearm frame at neutral these are [0.003123, -0.046503, 0.006432] and [-0.0016, -0.049003, 0.017999], i.e. 4-9 mm more posterior than the arm26 point.
  source_wrap_objects_ignored_in_main_numbers:
  - BIClonghh (ellipsoid at the humeral head, path range 2-3)
  max_isometric_force_N: 624.3
  optimal_fiber_length_m: 0.1157
  tendon_slack_length_m: 0.2723
  pennation_angle_rad: 0.0
  pennation_angle_deg: 0.0
  computed:
    flexion_deg: [0, 45, 90, 130]
    mtu_length_m: [0.42117, 0.40376, 0.37026, 0.33732]
    moment_arm_m: [0.00938, 0.03403, 0.04875, 0.04031]
    straight_line_passes_through_own_elbow_wrap_object:
      wrap_object: Elbow_BIC_BRD (MoBL humerus ellipsoid)
      at_flexion_deg: [0]
      meaning: at these angles the source model would wrap the path over the object, so the straight-line length/moment arm there is not what OpenSim gives (in MoBL-ARMS the biceps wraps over this object; arm26 has no elbow
        wrap for the biceps)
    wrap_check:
      wrap_object: 'Elbow_BIC_BRD ellipsoid (MoBL humerus: centre [0.0019,-0.289,-0.014], xyz rot [-0.128631,0.137532,0.0307178], radii [0.015,0.015,0.1]) approximated as a cylinder of radius 0.015 along its long axis'
      segment: BIClong-P8 -> BIClong-P9
      method: 'own approximation: shortest helical path over an infinite cylinder (not the OpenSim algorithm, quadrant limits ignored)'
      mtu_length_m: [0.42131, 0.40376, 0.37026, 0.33732]
      moment_arm_m: [0.01224, 0.03403, 0.04875, 0.04031]
      wrap_engaged: [true, false, false, false]
  parameter_set: arm26 = Holzbaur 2005 values
  moment_arm_crosscheck_MoBL_insertion:
    note: straight lines P(last humerus point) -> MoBL moving point -> MoBL radius insertion at neutral pro_sup; moment arm only
    flexion_deg: [0, 45, 90, 130]
    moment_arm_m: [0.0067, 0.03076, 0.04575, 0.03984]
- name: BICshort
  seed_index: 9
  seed_label: HF
  latin_name: caput breve musculi bicipitis brachii
  action: flexor (also crosses the shoulder; supinator)
  source:
    repo: opensim-org/opensim-models
    path: Models/Arm26/arm26.osim
    commit: 84b487c4e3245359a64381e01f01b9cf4772d457
  origin:
    name: BICshort-P1
    body: scapula (arm26 body "base", fixed to the thorax)
    frame: humerus_elbow
    point_m: [0.01612, 0.28509, -0.02295]
    source_point_m: [0.004675, -0.01231, 0.13475]
  via_points:
  - name: BICshort-P2
    body: scapula (arm26 body "base", fixed to the thorax)
    frame: humerus_elbow
    point_m: [0.00437, 0.25736, -0.01263]
    source_point_m: [-0.007075, -0.04004, 0.14507]
  - name: BICshort-P3
    body: humerus
    frame: humerus_elbow
    point_m: [0.00507, 0.21464, 0.00129]
    source_point_m: [0.01117, -0.07576, -0.01101]
  - name: BICshort-P4
    body: humerus
    frame: humerus_elbow
    point_m: [0.01093, 0.16915, 0.00151]
    source_point_m: [0.01703, -0.12125, -0.01079]
  - name: BICshort-P5
    body: humerus
    frame: humerus_elbow
    point_m: [0.0167, 0.115, 0.006]
    source_point_m: [0.0228, -0.1754, -0.0063]
  insertion:
    name: BICshort-P6
    body: ulna
    frame: forearm
    point_m: [0.00751, -0.04839, 0.02179]
    source_point_m: [0.00751, -0.04839, 0.02179]
    note: arm26 puts the radial-tuberosity insertion on its single forearm body. MoBL-ARMS (Holzbaur-derived) instead uses a pro_sup-dependent MovingPathPoint on the radius ([0.00272316,-0.035,-0.0135667] at pro_sup 0) and
      the radius point [-0.002,-0.0375,-0.002]; in the forearm frame at neutral these are [0.003123, -0.046503, 0.006432] and [-0.0016, -0.049003, 0.017999], i.e. 4-9 mm more posterior than the arm26 point.
  source_wrap_objects_ignored_in_main_numbers:
  - none in arm26
  max_isometric_force_N: 435.56
  optimal_fiber_length_m: 0.1321
  tendon_slack_length_m: 0.1923
  pennation_angle_rad: 0.0
  pennation_angle_deg: 0.0
  computed:
    flexion_deg: [0, 45, 90, 130]
    mtu_length_m: [0.34169, 0.32428, 0.29077, 0.25783]
    moment_arm_m: [0.00938, 0.03403, 0.04875, 0.04031]
    straight_line_passes_through_own_elbow_wrap_object:
      wrap_object: Elbow_BIC_BRD (MoBL humerus ellipsoid)
      at_flexion_deg: [0]
      meaning: at these angles the source model would wrap the path over the object, so the straight-line length/moment arm there is not what OpenSim gives (in MoBL-ARMS the biceps wraps over this object; arm26 has no elbow
        wrap for the biceps)
    wrap_check:
      wrap_object: 'Elbow_BIC_BRD ellipsoid (MoBL humerus: centre [0.0019,-0.289,-0.014], xyz rot [-0.128631,0.137532,0.0307178], radii [0.015,0.015,0.1]) approximated as a cylinder of radius 0.015 along its long axis'
      segment: BICshort-P5 -> BICshort-P6
      method: 'own approximation: shortest helical path over an infinite cylinder (not the OpenSim algorithm, quadrant limits ignored)'
      mtu_length_m: [0.34182, 0.32428, 0.29077, 0.25783]
      moment_arm_m: [0.01224, 0.03403, 0.04875, 0.04031]
      wrap_engaged: [true, false, false, false]
  parameter_set: arm26 = Holzbaur 2005 values
  moment_arm_crosscheck_MoBL_insertion:
    note: straight lines P(last humerus point) -> MoBL moving point -> MoBL radius insertion at neutral pro_sup; moment arm only
    flexion_deg: [0, 45, 90, 130]
    moment_arm_m: [0.0067, 0.03076, 0.04575, 0.03984]
forearm_hand_segment:
  arm26:
    source:
      repo: opensim-org/opensim-models
      path: Models/Arm26/arm26.osim
      commit: 84b487c4e3245359a64381e01f01b9cf4772d457
    body: r_ulna_radius_hand
    mass_kg: 1.534315
    com_forearm_frame_m: [0.0, -0.181479, 0.0]
    inertia_about_com_kgm2:
      Ixx: 0.019281
      Iyy: 0.001571
      Izz: 0.020062
      Ixy: 0.0
      Ixz: 0.0
      Iyz: 0.0
    inertia_about_elbow_centre_forearm_frame_kgm2:
    - [0.069813, 0.0, 0.0]
    - [0.0, 0.001571, 0.0]
    - [0.0, 0.0, 0.070594]
    moment_of_inertia_about_flexion_axis_kgm2: 0.0705
    com_distance_from_flexion_axis_m: 0.181357
  MoBL_ARMS_composite_neutral:
    source:
      repo: stanfordnmbl/osim-rl
      path: osim/models/MoBL_ARMS_J.osim
      commit: 53052f5cd953b08624655ab71709b5ba2b6531b1
    parts:
      ulna:
        mass_kg: 1.1053
        com_forearm_frame_m: [0.009718, -0.095951, 0.024286]
      radius:
        mass_kg: 0.23359
        com_forearm_frame_m: [0.034034, -0.193062, 0.035599]
      hand:
        mass_kg: 0.5819
        com_forearm_frame_m: [0.019379, -0.311056, 0.046204]
    mass_kg: 1.92079
    com_forearm_frame_m: [0.015602, -0.172927, 0.032302]
    inertia_about_elbow_centre_forearm_frame_kgm2:
    - [0.083337, 0.006421, -0.001145]
    - [0.006421, 0.004085, 0.013712]
    - [-0.001145, 0.013712, 0.081275]
    moment_of_inertia_about_flexion_axis_kgm2: 0.082088
    com_distance_from_flexion_axis_m: 0.174581
    note: sum of ulna, radius and hand (proximal_row 0.0001 kg ignored); source inertias are about each COM in each body frame; radius and hand frames are only translated at neutral
  tensor_convention: 3x3 matrices are inertia tensors (off-diagonal = -sum(m x y), OpenSim convention) about the elbow centre, in forearm-frame axes; moment about the flexion axis = k^T I k. The seed J_y corresponds to moment_of_inertia_about_flexion_axis
    and OW to com_distance_from_flexion_axis.
