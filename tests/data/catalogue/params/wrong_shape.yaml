# Bad-input catalogue (cases.txt): a list of values, not a map
[0.08, 380, 3.6, 40, 4.0, 50, 2.8]
