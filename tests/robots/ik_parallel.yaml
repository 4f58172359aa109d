# ik_parallel: an arm with joints 2-4 parallel (the UR family), lengths and offsets parameters
# (test-only); the closed-form IK test draws random arms of this family by setting Params.
name: ik_parallel
convention: standard
parameters: {a1: 0.05, a2: -0.42, a3: -0.39, d1: 0.09, d2: 0.03, d3: -0.02, d4: 0.11, d5: 0.095, d6: 0.08, tw1: 1.4, tw4: 1.5}
joints:
  - {type: revolute, a: a1, alpha: tw1, d: d1}
  - {type: revolute, a: a2, alpha: 0, d: d2}
  - {type: revolute, a: a3, alpha: 0, d: d3}
  - {type: revolute, a: 0, alpha: tw4, d: d4}
  - {type: revolute, a: 0, alpha: -90deg, d: d5}
  - {type: revolute, a: 0, alpha: 0, d: d6}
task_rows: [vx, vy, vz, wx, wy, wz]
