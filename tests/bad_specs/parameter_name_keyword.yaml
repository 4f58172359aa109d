# bad spec: a parameter named after a C++ keyword
name: arm
parameters:
  int: 0.4
joints:
  - {type: revolute, a: int, alpha: 0, d: 0, theta: 0}
