# general6r: a 6R arm with non-zero a and d on every link and twists of +-90 degrees, all link
# lengths symbolic. No closed-form-friendly structure (no parallel or intersecting axes): the
# robustness case of the determinant path (bench/generation_bench.py).
name: general6r
convention: standard
parameters:
  a1: 0.11
  a2: 0.43
  a3: 0.07
  a4: 0.05
  a5: 0.03
  a6: 0.02
  d1: 0.35
  d2: 0.13
  d3: 0.09
  d4: 0.41
  d5: 0.06
  d6: 0.08
joints:
  - {type: revolute, a: a1, alpha: 90deg, d: d1, theta: 0}
  - {type: revolute, a: a2, alpha: -90deg, d: d2, theta: 0}
  - {type: revolute, a: a3, alpha: 90deg, d: d3, theta: 0}
  - {type: revolute, a: a4, alpha: -90deg, d: d4, theta: 0}
  - {type: revolute, a: a5, alpha: 90deg, d: d5, theta: 0}
  - {type: revolute, a: a6, alpha: -90deg, d: d6, theta: 0}
