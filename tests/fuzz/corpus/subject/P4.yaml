# Subject P4: Table 2 of Yu & Wilson (journal), lengths converted from mm to m.
# Joint limits: sec. 6 of the journal (measured on P1, used for every subject).
subject: P4
body: {height: 1.70, mass: 54}
arm:
  m_arm: 0.96     # kg, "Forearm + hand weight"
  d11: 0.045      # 45 mm
  d12: 0.275      # 275 mm
  d21: 0.050      # 50 mm
  d22: 0.248      # 248 mm
  x1t: 0.112      # 112 mm
  x2t: 0.126      # 126 mm
  x10: 0.145      # 145 mm
  x20: 0.156      # 156 mm
  l_arm: 0.340    # 340 mm
  d_arm: 0.152    # 152 mm
  d_load: 0.292   # 292 mm
  r_arm: 0.035    # 35 mm
  J: {0: 0.0373, 1: 0.137, 2: 0.235}   # kg m^2 per hand load [kg], as listed
limits: {theta_lim1: 2.618, theta_lim2: 0.873}
