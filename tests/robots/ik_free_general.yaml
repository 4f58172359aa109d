# ik_free_general: a seven-joint arm of general geometry (test-only): no axes meet and none are
# parallel, so fixing any one joint leaves a six-joint arm without a closed form, and inverse()
# with the free joint is the general 6R elimination on the other six (issue 15). Numeric lengths
# and twists of 30, 45, 60, 90 and 150 degrees (the generic rank analysis of a 6 x 7 Jacobian with
# every length a parameter is too large for a test).
name: ik_free_general
convention: standard
joints:
  - {type: revolute, a: 0.11, alpha: 60deg, d: 0.30, limits: [-170deg, 170deg]}
  - {type: revolute, a: 0.32, alpha: 30deg, d: 0.12, limits: [-120deg, 120deg]}
  - {type: revolute, a: 0.07, alpha: -45deg, d: -0.08, limits: [-170deg, 170deg]}
  - {type: revolute, a: 0.29, alpha: 150deg, d: 0.21, limits: [-120deg, 120deg]}
  - {type: revolute, a: 0.06, alpha: 90deg, d: 0.07, limits: [-170deg, 170deg]}
  - {type: revolute, a: 0.09, alpha: -60deg, d: -0.05, limits: [-120deg, 120deg]}
  - {type: revolute, a: 0.04, alpha: 45deg, d: 0.10, limits: [-175deg, 175deg]}
task_rows: [vx, vy, vz, wx, wy, wz]
