# bad spec: an angle with a 'rad' suffix
name: arm
parameters:
  a2: 0.4
  d4: 0.3
joints:
  - {type: revolute, a: 0, alpha: 90deg, d: 0, theta: 0}
  - {type: revolute, a: a2, alpha: 0, d: 0, theta: 1.5rad}
  - {type: revolute, a: 0, alpha: 90deg, d: d4, theta: 0}
