# bad spec: more significant digits than a double holds
name: arm
parameters:
  a2: 0.43180000000000001
joints:
  - {type: revolute, a: a2, alpha: 0, d: 0, theta: 0}
