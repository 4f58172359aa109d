# ik_general: a general 6R arm, every length and twist a parameter (test-only). No axes meet and
# none are parallel at the defaults, so no closed form exists and inverse() is the general 6R
# elimination; the IK test draws random arms (twists of 30 and 60 degrees and others, every a and
# d non-zero) by setting Params at run time.
name: ik_general
convention: standard
parameters: {a1: 0.12, a2: 0.45, a3: 0.08, a4: 0.11, a5: 0.07, a6: 0.05,
             d1: 0.31, d2: 0.13, d3: -0.09, d4: 0.38, d5: 0.06, d6: 0.09,
             al1: 1.1, al2: 0.4, al3: -1.3, al4: 0.9, al5: -0.7, al6: 0.3}
joints:
  - {type: revolute, a: a1, alpha: al1, d: d1}
  - {type: revolute, a: a2, alpha: al2, d: d2}
  - {type: revolute, a: a3, alpha: al3, d: d3}
  - {type: revolute, a: a4, alpha: al4, d: d4}
  - {type: revolute, a: a5, alpha: al5, d: d5}
  - {type: revolute, a: a6, alpha: al6, d: d6}
task_rows: [vx, vy, vz, wx, wy, wz]
