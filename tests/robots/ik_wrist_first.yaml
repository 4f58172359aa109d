# ik_wrist_first: a spherical wrist at the start (the axes of joints 1-3 meet in one point), every
# other length a parameter (test-only). Axes 5 and 6 are skew, so on the reversed chain the
# position problem is the quartic case; the closed-form IK test draws random arms of this family.
name: ik_wrist_first
convention: standard
parameters: {d1: 0.3, a3: 0.05, d3: 0.1, a4: 0.4, d4: -0.07, a5: 0.12, d5: 0.2, d6: 0.08}
joints:
  - {type: revolute, a: 0, alpha: 90deg, d: d1}
  - {type: revolute, a: 0, alpha: -90deg, d: 0}
  - {type: revolute, a: a3, alpha: -105deg, d: d3}
  - {type: revolute, a: a4, alpha: 15deg, d: d4}
  - {type: revolute, a: a5, alpha: 75deg, d: d5}
  - {type: revolute, a: 0, alpha: 0, d: d6}
task_rows: [vx, vy, vz, wx, wy, wz]
