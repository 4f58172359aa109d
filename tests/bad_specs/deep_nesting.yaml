# bad spec: nested 40 levels deep
name: arm
description: [[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]
joints:
  - {type: revolute, a: 0, alpha: 90deg, d: 0, theta: 0}
