# bad spec: a parameter given as an angle literal
name: arm
parameters:
  tilt: 15deg
joints:
  - {type: revolute, a: 0, alpha: tilt, d: 0, theta: 0}
