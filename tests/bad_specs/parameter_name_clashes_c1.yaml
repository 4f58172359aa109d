# bad spec: a parameter named like a generated cosine
name: arm
parameters:
  c1: 0.4
joints:
  - {type: revolute, a: c1, alpha: 0, d: 0, theta: 0}
