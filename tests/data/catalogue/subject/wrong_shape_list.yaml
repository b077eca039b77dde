# Bad-input catalogue (cases.txt): a list, not a map
- subject: C1
- body: {height: 1.65, mass: 55}
