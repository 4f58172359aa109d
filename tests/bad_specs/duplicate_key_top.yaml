# bad spec: name given twice
name: arm
joints:
  - {type: revolute, a: 0, alpha: 90deg, d: 0, theta: 0}
name: other
