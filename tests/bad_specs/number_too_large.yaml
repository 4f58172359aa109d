# bad spec: a length of 1e20 metres
name: arm
parameters:
  a2: 1e20
joints:
  - {type: revolute, a: a2, alpha: 0, d: 0, theta: 0}
