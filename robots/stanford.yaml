# stanford: the Stanford arm (RRPRRR, spherical wrist), standard DH.
# Source: Spong, Hutchinson & Vidyasagar, "Robot Modeling and Control",
# DH table of the Stanford manipulator. Joint 3 is prismatic (d3 = q3).
# The numeric defaults d2, d6 are illustrative values.
name: stanford
convention: standard
parameters:
  d2: 0.154
  d6: 0.263
joints:
  - {type: revolute, a: 0, alpha: -90deg, d: 0, theta: 0}
  - {type: revolute, a: 0, alpha: 90deg, d: d2, theta: 0}
  - {type: prismatic, a: 0, alpha: 0, d: 0, theta: 0, limits: [0.1, 1.0]}   # d3 = q3
  - {type: revolute, a: 0, alpha: -90deg, d: 0, theta: 0}
  - {type: revolute, a: 0, alpha: 90deg, d: 0, theta: 0}
  - {type: revolute, a: 0, alpha: 0, d: d6, theta: 0}
