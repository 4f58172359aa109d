# bad spec: parameters as a list
name: arm
parameters: [a2, d4]
joints:
  - {type: revolute, a: 0, alpha: 90deg, d: 0, theta: 0}
