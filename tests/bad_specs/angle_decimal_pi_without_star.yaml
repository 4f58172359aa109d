# bad spec: 0.5pi instead of 0.5*pi
name: arm
joints:
  - {type: revolute, a: 0, alpha: 0.5pi, d: 0, theta: 0}
