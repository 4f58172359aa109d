# puma560: Unimation PUMA 560, six revolute joints, standard DH.
# Source: P. Corke, Robotics Toolbox (mdl_puma560 / "Robotics, Vision and
# Control"), kinematic parameters after Corke & Armstrong-Helouvry (1994).
name: puma560
convention: standard
parameters:
  a2: 0.4318
  a3: 0.0203
  d3: 0.15005
  d4: 0.4318
joints:
  - {type: revolute, a: 0, alpha: 90deg, d: 0, theta: 0}
  - {type: revolute, a: a2, alpha: 0, d: 0, theta: 0}
  - {type: revolute, a: a3, alpha: -90deg, d: d3, theta: 0}
  - {type: revolute, a: 0, alpha: 90deg, d: d4, theta: 0}
  - {type: revolute, a: 0, alpha: -90deg, d: 0, theta: 0}
  - {type: revolute, a: 0, alpha: 0, d: 0, theta: 0}
task_rows: [vx, vy, vz, wx, wy, wz]
