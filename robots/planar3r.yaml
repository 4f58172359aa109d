# planar3r: planar three-link RRR arm (all axes parallel to z), standard DH.
# Source: textbook planar 3R arm (e.g. Spong et al., Craig); lengths illustrative.
# Task: planar velocity (vx, vy) and rotation about z (wz): a 3x3 Jacobian.
name: planar3r
convention: standard
parameters:
  L1: 0.4
  L2: 0.3
  L3: 0.2
joints:
  - {type: revolute, a: L1, alpha: 0, d: 0, theta: 0}
  - {type: revolute, a: L2, alpha: 0, d: 0, theta: 0}
  - {type: revolute, a: L3, alpha: 0, d: 0, theta: 0}
task_rows: [vx, vy, wz]
