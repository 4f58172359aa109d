# ur5: Universal Robots UR5 (CB-series), six revolute joints, standard DH.
# Source: Universal Robots, "DH parameters for calculations of kinematics and
# dynamics" (UR support article). a2 and a3 are negative in UR's table.
name: ur5
convention: standard
parameters:
  d1: 0.089159
  a2: -0.425
  a3: -0.39225
  d4: 0.10915
  d5: 0.09465
  d6: 0.0823
joints:
  - {type: revolute, a: 0, alpha: 90deg, d: d1, theta: 0}
  - {type: revolute, a: a2, alpha: 0, d: 0, theta: 0}
  - {type: revolute, a: a3, alpha: 0, d: 0, theta: 0}
  - {type: revolute, a: 0, alpha: 90deg, d: d4, theta: 0}
  - {type: revolute, a: 0, alpha: -90deg, d: d5, theta: 0}
  - {type: revolute, a: 0, alpha: 0, d: d6, theta: 0}
