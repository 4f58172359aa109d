# bad spec: no joints
name: arm
parameters:
  a2: 0.4
