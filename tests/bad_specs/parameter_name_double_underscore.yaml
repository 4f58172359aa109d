# bad spec: a parameter name containing __
name: arm
parameters:
  link__1: 0.4
joints:
  - {type: revolute, a: link__1, alpha: 0, d: 0, theta: 0}
