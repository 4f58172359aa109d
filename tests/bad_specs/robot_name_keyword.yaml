# bad spec: a robot named after a C++ keyword
name: int
joints:
  - {type: revolute, a: 0, alpha: 90deg, d: 0, theta: 0}
