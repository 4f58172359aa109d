# bad spec: a parameter named like a generated temporary
name: arm
parameters:
  t0: 0.4
joints:
  - {type: revolute, a: t0, alpha: 0, d: 0, theta: 0}
