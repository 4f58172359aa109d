# bad spec: a list used as a key (found by the fuzzer: crashed kinegen)
name: arm
? [a, b]
: 1
joints:
  - {type: revolute, a: 0, alpha: 90deg, d: 0, theta: 0}
