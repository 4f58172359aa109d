# bad spec: an empty key (found by the fuzzer: "? :" crashed kinegen with an internal error)
name: arm
~: 1
joints:
  - {type: revolute, a: 0, alpha: 90deg, d: 0, theta: 0}
