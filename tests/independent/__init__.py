"""An independent simulator of the Yu & Wilson free-fall protocol, for testing armfit.

It shares no code with armfit: its own equations of motion (journal sec. 3.3, eqs. 1-12,
muscle torques with the energy-consistent sign), its own event-driven integration on SciPy,
its own marker kinematics, Vicon CSV writer and hidden effects, and an evaluation harness
that runs armfit_cli on its protocols. See docs/independent-generator.md.
"""
