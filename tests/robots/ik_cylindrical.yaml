# ik_cylindrical: a cylindrical arm (joint 1 revolute, joints 2 and 3 prismatic, the second slide at
# right angles to the first) with a spherical wrist at joints 4-6, every length, offset and the
# other twists parameters (test-only); the closed-form IK test draws random arms of this family by
# setting Params. Joint 2's twist is fixed: as a parameter it makes `kinegen analyze` stop with
# "internal error: not a polynomial term: sa0^(-1)" (the analysis, not the IK).
name: ik_cylindrical
convention: standard
parameters: {a1: 0.05, d1: 0.3, a2: 0.04, tw1: 0.4, a3: 0.03, tw3: 0.2, d4: 0.1, tw4: 1.5, tw5: -1.4, a6: 0.02, d6: 0.08}
joints:
  - {type: revolute, a: a1, alpha: tw1, d: d1}
  - {type: prismatic, a: a2, alpha: -90deg, d: 0, theta: 0}
  - {type: prismatic, a: a3, alpha: tw3, d: 0, theta: 0}
  - {type: revolute, a: 0, alpha: tw4, d: d4}
  - {type: revolute, a: 0, alpha: tw5, d: 0}
  - {type: revolute, a: a6, alpha: 0, d: d6}
task_rows: [vx, vy, vz, wx, wy, wz]
