# bad spec: 2*pi/0.0, a division by zero written as a decimal
name: arm
joints:
  - {type: revolute, a: 0, alpha: 2*pi/0.0, d: 0, theta: 0}
