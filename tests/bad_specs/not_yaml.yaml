# bad spec: not YAML (an unclosed flow mapping)
name: arm
joints:
  - {type: revolute, a: 0
  - {type: revolute}
