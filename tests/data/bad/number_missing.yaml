# a key without a value
subject: X
body:
  height: 1.65
  mass:
