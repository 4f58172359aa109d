# scara: SCARA arm (RRPR), standard DH.
# Source: Spong, Hutchinson & Vidyasagar, "Robot Modeling and Control",
# DH table of the SCARA manipulator (d1 = 0 as in Spong; d4 is the tool offset).
# Joint 3 is prismatic (d3 = q3); z2 points down (alpha_2 = 180deg), so q3 > 0
# lowers the tool. Only vx, vy, vz, wz are controllable: a 4x4 task Jacobian.
name: scara
convention: standard
parameters:
  L1: 0.325
  L2: 0.275
  d4: 0.1
joints:
  - {type: revolute, a: L1, alpha: 0, d: 0, theta: 0}
  - {type: revolute, a: L2, alpha: 180deg, d: 0, theta: 0}
  - {type: prismatic, a: 0, alpha: 0, d: 0, theta: 0, limits: [0, 0.2]}   # d3 = q3
  - {type: revolute, a: 0, alpha: 0, d: d4, theta: 0}
task_rows: [vx, vy, vz, wz]
