# unterminated flow map
subject: X
body: {height: 1.65, mass: 55
limits: {theta_lim1: 2.618}
