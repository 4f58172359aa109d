# bad spec: an unknown DH convention
name: arm
convention: modifed
joints:
  - {type: revolute, a: 0, alpha: 90deg, d: 0, theta: 0}
