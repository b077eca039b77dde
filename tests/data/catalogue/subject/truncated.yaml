# Bad-input catalogue (cases.txt): 
subject: C1
body: {height: 1.65, mass: 55}
arm: {m_arm: 0.92, d11: 0.045, d12: 0.269, d21: 0.045, d22: 0.240, x1t: 0.100, x2t: 0.123,
      x10: 