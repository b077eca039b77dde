# Subject P1: fitted passive parameters, Table 3 of Yu & Wilson (journal).
subject: P1
note: "Table 3 of Yu & Wilson (journal), as published"
b_arm: 0.221    # N m s/rad
k_m1:  207      # N/m
b_m1:  0.0395   # N s/m
k_m2:  126      # N/m
b_m2:  1.99     # N s/m
k_lim: 0.0361   # N m/rad
b_lim: 6.00e-3  # N m s/rad
