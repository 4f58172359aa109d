# bad spec: a divisor of pi too large to read
name: arm
joints:
  - {type: revolute, a: 0, alpha: pi/12345678, d: 0, theta: 0}
