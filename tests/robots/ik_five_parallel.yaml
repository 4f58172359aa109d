# ik_five_parallel: five revolute joints with joints 2-4 parallel (a yaw, pitch, pitch, pitch,
# roll arm with offsets), task rows vx vy vz wx wy; the main lengths and offsets are parameters,
# the twists fixed (with parameter twists the singularity analysis of a five-joint arm takes
# minutes). Test-only: the closed-form IK test draws random arms of this family by setting Params.
name: ik_five_parallel
convention: standard
parameters: {d1: 0.3, a2: 0.4, a3: 0.35, d4: 0.06, d5: 0.08}
joints:
  - {type: revolute, a: 0.05, alpha: 90deg, d: d1}
  - {type: revolute, a: a2, alpha: 0, d: 0.03}
  - {type: revolute, a: a3, alpha: 0, d: -0.02}
  - {type: revolute, a: 0.04, alpha: -90deg, d: d4}
  - {type: revolute, a: 0.03, alpha: 0, d: d5}
task_rows: [vx, vy, vz, wx, wy]
