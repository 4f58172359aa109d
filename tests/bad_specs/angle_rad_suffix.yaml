# bad spec: radians written with a 'rad' suffix (plain numbers are radians already)
name: arm
parameters:
  a2: 0.4
joints:
  - {type: revolute, a: 0, alpha: 1.5708rad, d: 0, theta: 0}
  - {type: revolute, a: a2, alpha: 0, d: 0, theta: 0}
