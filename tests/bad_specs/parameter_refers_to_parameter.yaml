# bad spec: a parameter defined by another parameter
name: arm
parameters:
  a2: 0.4
  a3: a2
joints:
  - {type: revolute, a: a2, alpha: 0, d: a3, theta: 0}
