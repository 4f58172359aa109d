# bad spec: a parameter named like a generated constant
name: arm
parameters:
  kc0: 0.4
joints:
  - {type: revolute, a: kc0, alpha: 0, d: 0, theta: 0}
