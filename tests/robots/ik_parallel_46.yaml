# ik_parallel_46: joints 4-6 parallel and the axes of joints 1 and 2 meeting (the family of
# parallel joints 1-3 read backwards), every length, offset and the three twists parameters
# (test-only); the closed-form IK test draws random arms of this family by setting Params.
name: ik_parallel_46
convention: standard
parameters: {d1: 0.09, a2: 0.05, d2: 0.03, a3: 0.06, d3: -0.02, a4: 0.4, d4: 0.11, a5: 0.35, d5: 0.095, a6: 0.04, d6: 0.08, tw1: 1.4, tw2: -1.2, tw3: 1.5}
joints:
  - {type: revolute, a: 0, alpha: tw1, d: d1}
  - {type: revolute, a: a2, alpha: tw2, d: d2}
  - {type: revolute, a: a3, alpha: tw3, d: d3}
  - {type: revolute, a: a4, alpha: 0, d: d4}
  - {type: revolute, a: a5, alpha: 0, d: d5}
  - {type: revolute, a: a6, alpha: 0, d: d6}
task_rows: [vx, vy, vz, wx, wy, wz]
