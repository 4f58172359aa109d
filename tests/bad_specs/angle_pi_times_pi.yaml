# bad spec: pi*pi is not a rational multiple of pi
name: arm
joints:
  - {type: revolute, a: 0, alpha: pi*pi, d: 0, theta: 0}
