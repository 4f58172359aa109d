# bad spec: an alias inside its own anchor
name: arm
description: &loop [a, *loop]
joints:
  - {type: revolute, a: 0, alpha: 90deg, d: 0, theta: 0}
