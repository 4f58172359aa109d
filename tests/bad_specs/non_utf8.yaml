# bad spec: Latin-1, not UTF-8
name: arm
description: the robot from München
joints:
  - {type: revolute, a: 0, alpha: 90deg, d: 0, theta: 0}
