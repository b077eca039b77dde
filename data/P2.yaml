# Subject P2: Table 2 of Yu & Wilson (journal), lengths converted from mm to m.
# Joint limits: sec. 6 of the journal (measured on P1, used for every subject).
subject: P2
body: {height: 1.75, mass: 74}
arm:
  m_arm: 1.28     # kg, "Forearm + hand weight"
  d11: 0.050      # 50 mm
  d12: 0.285      # 285 mm
  d21: 0.050      # 50 mm
  d22: 0.255      # 255 mm
  x1t: 0.116      # 116 mm
  x2t: 0.130      # 130 mm
  x10: 0.150      # 150 mm
  x20: 0.161      # 161 mm
  l_arm: 0.370    # 370 mm
  d_arm: 0.163    # 163 mm
  d_load: 0.360   # 360 mm
  r_arm: 0.039    # 39 mm
  J: {0: 0.0589, 1: 0.168, 2: 0.277}   # kg m^2 per hand load [kg], as listed
limits: {theta_lim1: 2.618, theta_lim2: 0.873}
