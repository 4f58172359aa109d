# ik_five_wrist_rows: five revolute joints with axes 4 and 5 meeting at the tool point, task rows
# vx vy vz wx wy: inverse() solves the controlled rows (the position and the base z axis seen
# from the tool). The lengths and offsets are parameters, the twists fixed; the tool frame is
# turned so that no tool axis is along axis 5. Test-only: the closed-form IK test draws random
# arms of this family by setting Params.
name: ik_five_wrist_rows
convention: standard
parameters: {a1: 0.05, d1: 0.3, a2: 0.4, a3: 0.04, d4: 0.35}
joints:
  - {type: revolute, a: a1, alpha: 90deg, d: d1}
  - {type: revolute, a: a2, alpha: 0, d: 0.03}
  - {type: revolute, a: a3, alpha: 90deg, d: 0}
  - {type: revolute, a: 0, alpha: -90deg, d: d4}
  - {type: revolute, a: 0, alpha: 0, d: 0}
tool: {rpy: [30deg, 45deg, 0]}
task_rows: [vx, vy, vz, wx, wy]
