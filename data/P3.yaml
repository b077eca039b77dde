# Subject P3: Table 2 of Yu & Wilson (journal), lengths converted from mm to m.
# Joint limits: sec. 6 of the journal (measured on P1, used for every subject).
subject: P3
body: {height: 1.80, mass: 75}
arm:
  m_arm: 1.88     # kg, "Forearm + hand weight"
  d11: 0.0375     # 37.5 mm
  d12: 0.250      # 250 mm
  d21: 0.055      # 55 mm
  d22: 0.248      # 248 mm
  x1t: 0.120      # 120 mm
  x2t: 0.135      # 135 mm
  x10: 0.155      # 155 mm
  x20: 0.140      # 140 mm
  l_arm: 0.380    # 380 mm
  d_arm: 0.168    # 168 mm
  d_load: 0.330   # 330 mm
  r_arm: 0.040    # 40 mm
  J: {0: 0.0912, 1: 0.200, 2: 0.309}   # kg m^2 per hand load [kg], as listed
limits: {theta_lim1: 2.618, theta_lim2: 0.873}
