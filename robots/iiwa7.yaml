# iiwa7: KUKA LBR iiwa 7 R800, seven revolute joints (redundant), standard DH.
# Source: the commonly used DH model of the LBR iiwa 7 R800 (link lengths from
# KUKA's specification: 0.34 + 0.4 + 0.4 + 0.126 m); joint limits from KUKA's
# LBR iiwa specification. The 6x7 Jacobian has no determinant; generic rank 6.
name: iiwa7
convention: standard
parameters:
  d1: 0.34
  d3: 0.4
  d5: 0.4
  d7: 0.126
joints:
  - {type: revolute, a: 0, alpha: -90deg, d: d1, theta: 0, limits: [-170deg, 170deg]}
  - {type: revolute, a: 0, alpha: 90deg, d: 0, theta: 0, limits: [-120deg, 120deg]}
  - {type: revolute, a: 0, alpha: 90deg, d: d3, theta: 0, limits: [-170deg, 170deg]}
  - {type: revolute, a: 0, alpha: -90deg, d: 0, theta: 0, limits: [-120deg, 120deg]}
  - {type: revolute, a: 0, alpha: -90deg, d: d5, theta: 0, limits: [-170deg, 170deg]}
  - {type: revolute, a: 0, alpha: 90deg, d: 0, theta: 0, limits: [-120deg, 120deg]}
  - {type: revolute, a: 0, alpha: 0, d: d7, theta: 0, limits: [-175deg, 175deg]}
