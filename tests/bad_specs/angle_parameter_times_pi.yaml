# bad spec: a parameter times pi (a multiple of pi takes numbers only)
name: arm
parameters:
  a2: 0.4
  k: 0.5
joints:
  - {type: revolute, a: 0, alpha: k*pi, d: 0, theta: 0}
  - {type: revolute, a: a2, alpha: 0, d: 0, theta: 0}
