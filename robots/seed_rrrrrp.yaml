# seed_rrrrrp: the RRRRRP arm from the seed paper (five revolute joints and a
# prismatic sixth joint). Standard DH table as given in the seed paper.
#
# NOTE: this arm is singular everywhere, and that is expected: alpha_1 = 0 and
# a_1 = 0, so the axis of joint 2 (z1, through (0,0,H)) lies on the axis of
# joint 1 (z0). Joints 1 and 2 turn about the same line, so the 6x6 Jacobian
# never has rank 6 (its generic rank is 5).
name: seed_rrrrrp
convention: standard
parameters:
  H: 0.3
  L1: 0.4
  L2: 0.35
  L3: 0.1
  L4: 0.08
joints:
  - {type: revolute, a: 0, alpha: 0, d: H, theta: 0}
  - {type: revolute, a: 0, alpha: 90deg, d: 0, theta: 0}
  - {type: revolute, a: L1, alpha: 0, d: 0, theta: 0}
  - {type: revolute, a: L2, alpha: 0, d: 0, theta: 0}
  - {type: revolute, a: L3, alpha: 0, d: 0, theta: 0}
  - {type: prismatic, a: 0, alpha: 90deg, d: L4, theta: 0, limits: [0, 0.2]}   # d6 = q6 + L4
