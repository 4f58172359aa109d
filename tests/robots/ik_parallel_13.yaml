# ik_parallel_13: joints 1-3 parallel and the axes of joints 5 and 6 meeting, every length, offset
# and the three twists parameters (test-only); the closed-form IK test draws random arms of this
# family by setting Params.
name: ik_parallel_13
convention: standard
parameters: {a1: 0.4, d1: 0.09, a2: 0.35, d2: 0.03, a3: 0.05, d3: -0.02, a4: 0.06, d4: 0.11, d5: 0.095, a6: 0.04, d6: 0.08, tw3: 1.4, tw4: 1.5, tw5: -1.2}
joints:
  - {type: revolute, a: a1, alpha: 0, d: d1}
  - {type: revolute, a: a2, alpha: 0, d: d2}
  - {type: revolute, a: a3, alpha: tw3, d: d3}
  - {type: revolute, a: a4, alpha: tw4, d: d4}
  - {type: revolute, a: 0, alpha: tw5, d: d5}
  - {type: revolute, a: a6, alpha: 0, d: d6}
task_rows: [vx, vy, vz, wx, wy, wz]
