# bad spec: an infinite parameter
name: arm
parameters:
  a2: .inf
joints:
  - {type: revolute, a: a2, alpha: 0, d: 0, theta: 0}
