# bad spec: a reserved C++ identifier as a parameter name
name: arm
parameters:
  _L1: 0.4
joints:
  - {type: revolute, a: _L1, alpha: 0, d: 0, theta: 0}
