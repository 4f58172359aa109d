# jaco6: Kinova JACO, six revolute joints with the curved (non-spherical) wrist, standard DH.
# Source: Kinova's DH table of the 6-DOF JACO arm (D1..D6 = 0.2755, 0.41, 0.2073, 0.0741, 0.0741,
# 0.16 m, e2 = 0.0098 m; the wrist links turn by 2 aa = 60 deg, aa = 30 deg), with Kinova's
# effective offsets d4b = D3 + sin(aa) / sin(2 aa) D4, d5b = sin(aa) / sin(2 aa) (D4 + D5),
# d6b = sin(aa) / sin(2 aa) D5 + D6 written to 1e-6 m. No three axes meet and none are parallel,
# so there is no closed-form inverse: inverse() is the general 6R elimination (up to 16
# solutions). Joint limits left out (joints 2 and 3 are limited on the real arm).
name: jaco6
convention: standard
parameters:
  D1: 0.2755
  D2: 0.41
  e2: 0.0098
  d4b: 0.250082
  d5b: 0.085563
  d6b: 0.202782
joints:
  - {type: revolute, a: 0, alpha: 90deg, d: D1, theta: 0}
  - {type: revolute, a: D2, alpha: 180deg, d: 0, theta: 0}
  - {type: revolute, a: 0, alpha: 90deg, d: -e2, theta: 0}
  - {type: revolute, a: 0, alpha: 60deg, d: -d4b, theta: 0}
  - {type: revolute, a: 0, alpha: 60deg, d: -d5b, theta: 0}
  - {type: revolute, a: 0, alpha: 180deg, d: -d6b, theta: 0}
task_rows: [vx, vy, vz, wx, wy, wz]
