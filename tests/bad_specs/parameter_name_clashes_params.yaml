# bad spec: a parameter named like the generated struct
name: arm
parameters:
  Params: 0.4
joints:
  - {type: revolute, a: Params, alpha: 0, d: 0, theta: 0}
