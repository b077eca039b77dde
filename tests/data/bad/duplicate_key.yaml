# d11 given twice
subject: X
body: {height: 1.65, mass: 55}
arm:
  d11: 0.045
  d11: 0.050
