# Subject P4: fitted passive parameters, Table 3 of Yu & Wilson (journal).
subject: P4
note: "Table 3 of Yu & Wilson (journal), as published"
b_arm: 0.126    # N m s/rad
k_m1:  41.4     # N/m
b_m1:  0.110    # N s/m
k_m2:  0.419    # N/m
b_m2:  4.57     # N s/m
k_lim: 1.13e-6  # N m/rad
b_lim: 0.0106   # N m s/rad
