# bad spec: a robot name with capitals
name: UR5
joints:
  - {type: revolute, a: 0, alpha: 90deg, d: 0, theta: 0}
