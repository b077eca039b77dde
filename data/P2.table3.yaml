# Subject P2: fitted passive parameters, Table 3 of Yu & Wilson (journal).
subject: P2
note: "Table 3 of Yu & Wilson (journal), as published"
b_arm: 0.285    # N m s/rad
k_m1:  218      # N/m
b_m1:  0.188    # N s/m
k_m2:  148      # N/m
b_m2:  0.192    # N s/m
k_lim: 0.0436   # N m/rad
b_lim: 0.306    # N m s/rad
