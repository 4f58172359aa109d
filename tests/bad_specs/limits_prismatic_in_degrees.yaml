# bad spec: a prismatic joint with angle limits
name: arm
parameters:
  a2: 0.4
  d4: 0.3
joints:
  - {type: revolute, a: 0, alpha: 90deg, d: 0, theta: 0}
  - {type: revolute, a: a2, alpha: 0, d: 0, theta: 0}
  - {type: prismatic, a: 0, alpha: 0, d: 0, theta: 0, limits: [0, 90deg]}
