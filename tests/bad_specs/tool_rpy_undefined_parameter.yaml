# bad spec: the tool rotation names a parameter that is not defined
name: arm
parameters:
  d1: 0.089
joints:
  - {type: revolute, a: 0, alpha: 90deg, d: d1, theta: 0}
  - {type: revolute, a: 0.4, alpha: 0, d: 0, theta: 0}
tool: {rpy: [0, 0, yaw7]}
