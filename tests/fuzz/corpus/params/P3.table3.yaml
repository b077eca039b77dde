# Subject P3: fitted passive parameters, Table 3 of Yu & Wilson (journal).
subject: P3
note: "Table 3 of Yu & Wilson (journal), as published"
b_arm: 0.114    # N m s/rad
k_m1:  21.4     # N/m
b_m1:  0.920    # N s/m
k_m2:  389      # N/m
b_m2:  5.88     # N s/m
k_lim: 2.33     # N m/rad
b_lim: 0.0733   # N m s/rad
