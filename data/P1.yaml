# Subject P1: Table 2 of Yu & Wilson (journal), lengths converted from mm to m.
# Joint limits: sec. 6 of the journal (measured on P1, used for every subject).
subject: P1
body: {height: 1.65, mass: 55}
arm:
  m_arm: 0.92     # kg, "Forearm + hand weight"
  d11: 0.045      # 45 mm
  d12: 0.269      # 269 mm
  d21: 0.045      # 45 mm
  d22: 0.240      # 240 mm
  x1t: 0.100      # 100 mm
  x2t: 0.123      # 123 mm
  x10: 0.146      # 146 mm
  x20: 0.155      # 155 mm
  l_arm: 0.340    # 340 mm
  d_arm: 0.150    # 150 mm
  d_load: 0.330   # 330 mm
  r_arm: 0.035    # 35 mm
  J: {0: 0.0279, 1: 0.133, 2: 0.246}   # kg m^2 per hand load [kg], as listed
limits: {theta_lim1: 2.618, theta_lim2: 0.873}
