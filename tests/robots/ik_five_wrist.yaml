# ik_five_wrist: five revolute joints with axes 4 and 5 meeting (a two-axis wrist), task rows
# vx vy vz wx wy; the lengths and offsets are parameters, the twists fixed (with parameter twists
# the singularity analysis of a five-joint arm takes minutes). Test-only: the closed-form IK test
# draws random arms of this family by setting Params.
name: ik_five_wrist
convention: standard
parameters: {a1: 0.05, d1: 0.3, a2: 0.4, a3: 0.04, d4: 0.35, d5: 0.08}
joints:
  - {type: revolute, a: a1, alpha: 90deg, d: d1}
  - {type: revolute, a: a2, alpha: 0, d: 0.03}
  - {type: revolute, a: a3, alpha: 90deg, d: 0}
  - {type: revolute, a: 0, alpha: -90deg, d: d4}
  - {type: revolute, a: 0.03, alpha: 0, d: d5}
task_rows: [vx, vy, vz, wx, wy]
