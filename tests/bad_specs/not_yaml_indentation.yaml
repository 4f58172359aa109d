# bad spec: not YAML (a key at a bad indentation)
name: arm
joints:
  - type: revolute
     a: 0
