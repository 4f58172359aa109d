# bad spec: a parameter defined twice
name: arm
parameters:
  a2: 0.4
  a2: 0.5
joints:
  - {type: revolute, a: a2, alpha: 0, d: 0, theta: 0}
