# bad spec: no name
joints:
  - {type: revolute, a: 0, alpha: 90deg, d: 0, theta: 0}
