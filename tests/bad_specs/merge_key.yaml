# bad spec: a YAML merge key, which kinegen does not support
name: arm
parameters:
  a2: 0.4
joints:
  - &base {type: revolute, a: 0, alpha: 90deg, d: 0, theta: 0}
  - {<<: *base, a: a2, alpha: 0}
