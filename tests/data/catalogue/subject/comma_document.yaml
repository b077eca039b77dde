# Bad-input catalogue (cases.txt): a document that begins with a comma (yaml-cpp 0.7 looped forever on it)
, subject: C1
body: {height: 1.65, mass: 55}
