# ik_gantry: a gantry arm (joints 1-3 prismatic, not necessarily orthogonal) with a spherical wrist
# at joints 4-6, every length, twist and joint 2's angle a parameter (test-only); the closed-form
# IK test draws random arms of this family by setting Params.
name: ik_gantry
convention: standard
parameters: {a1: 0.05, tw1: -1.5, a2: 0.04, tw2: 1.5, th2: 1.5, a3: 0.03, tw3: 0.2, d4: 0.1, tw4: 1.5, tw5: -1.4, a6: 0.02, d6: 0.08}
joints:
  - {type: prismatic, a: a1, alpha: tw1, d: 0, theta: 0}
  - {type: prismatic, a: a2, alpha: tw2, d: 0, theta: th2}
  - {type: prismatic, a: a3, alpha: tw3, d: 0, theta: 0}
  - {type: revolute, a: 0, alpha: tw4, d: d4}
  - {type: revolute, a: 0, alpha: tw5, d: 0}
  - {type: revolute, a: a6, alpha: 0, d: d6}
task_rows: [vx, vy, vz, wx, wy, wz]
