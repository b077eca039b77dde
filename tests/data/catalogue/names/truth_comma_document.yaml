,
# Bad-input catalogue (cases.txt, "Hardening II"): a truth file that begins with a comma (yaml-cpp LoadAll never returns on it)
synthetic: true
