# bad spec: a misspelt top-level key
name: arm
joint:
  - {type: revolute, a: 0, alpha: 90deg, d: 0, theta: 0}
