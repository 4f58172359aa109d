# bad spec: the base frame has a key that is neither xyz nor rpy
name: arm
parameters:
  d1: 0.089
joints:
  - {type: revolute, a: 0, alpha: 90deg, d: d1, theta: 0}
  - {type: revolute, a: 0.4, alpha: 0, d: 0, theta: 0}
base: {xyz: [0, 0, 0.5], rot: [0, 0, 90deg]}
