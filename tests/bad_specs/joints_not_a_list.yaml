# bad spec: joints is a mapping
name: arm
joints:
  type: revolute
  a: 0
