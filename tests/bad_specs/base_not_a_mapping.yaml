# bad spec: the base frame is a list, not {xyz: ..., rpy: ...}
name: arm
parameters:
  d1: 0.089
joints:
  - {type: revolute, a: 0, alpha: 90deg, d: d1, theta: 0}
  - {type: revolute, a: 0.4, alpha: 0, d: 0, theta: 0}
base: [0, 0, 0.5]
