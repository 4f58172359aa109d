# bad spec: a parameter value that is not a number
name: arm
parameters:
  a2: 0.4m
joints:
  - {type: revolute, a: a2, alpha: 0, d: 0, theta: 0}
