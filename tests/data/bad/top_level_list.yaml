# the top level must be a map
- subject: X
- body: {height: 1.65, mass: 55}
