# ik_pieper: a general arm with a spherical wrist, every length a parameter
# (test-only). Axes 1 and 2 neither meet nor are parallel, so the position problem is the quartic
# case; the closed-form IK test draws random arms of this family by setting Params at run time.
name: ik_pieper
convention: standard
parameters: {a1: 0.1, a2: 0.45, a3: 0.05, d1: 0.3, d2: 0.12, d3: -0.07, d4: 0.4, d6: 0.08}
joints:
  - {type: revolute, a: a1, alpha: 75deg, d: d1}
  - {type: revolute, a: a2, alpha: 15deg, d: d2}
  - {type: revolute, a: a3, alpha: -105deg, d: d3}
  - {type: revolute, a: 0, alpha: 90deg, d: d4}
  - {type: revolute, a: 0, alpha: -90deg, d: 0}
  - {type: revolute, a: 0, alpha: 0, d: d6}
task_rows: [vx, vy, vz, wx, wy, wz]
