# bad spec: 13 joints, one more than the supported maximum
name: arm
joints:
  - {type: revolute, a: 0, alpha: 90deg, d: 0, theta: 0}
  - {type: revolute, a: 0, alpha: 90deg, d: 0, theta: 0}
  - {type: revolute, a: 0, alpha: 90deg, d: 0, theta: 0}
  - {type: revolute, a: 0, alpha: 90deg, d: 0, theta: 0}
  - {type: revolute, a: 0, alpha: 90deg, d: 0, theta: 0}
  - {type: revolute, a: 0, alpha: 90deg, d: 0, theta: 0}
  - {type: revolute, a: 0, alpha: 90deg, d: 0, theta: 0}
  - {type: revolute, a: 0, alpha: 90deg, d: 0, theta: 0}
  - {type: revolute, a: 0, alpha: 90deg, d: 0, theta: 0}
  - {type: revolute, a: 0, alpha: 90deg, d: 0, theta: 0}
  - {type: revolute, a: 0, alpha: 90deg, d: 0, theta: 0}
  - {type: revolute, a: 0, alpha: 90deg, d: 0, theta: 0}
  - {type: revolute, a: 0, alpha: 90deg, d: 0, theta: 0}
