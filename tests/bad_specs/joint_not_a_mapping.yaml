# bad spec: a joint that is a plain value
name: arm
parameters:
  a2: 0.4
  d4: 0.3
joints:
  - {type: revolute, a: 0, alpha: 90deg, d: 0, theta: 0}
  - revolute
  - {type: revolute, a: 0, alpha: 90deg, d: d4, theta: 0}
