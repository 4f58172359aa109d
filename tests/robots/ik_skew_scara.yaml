# ik_skew_scara: a SCARA whose prismatic joint slides at 30 degrees to the vertical revolute axes
# (joints 1, 2 and 4 about z), task rows vx vy vz wz: the turns keep heights, so the height fixes
# the slide and the rest is planar; the slide's level part moves axis 4 in the plane. The lengths
# are parameters, the twists fixed. Test-only: the closed-form IK test draws random arms of this
# family by setting Params.
name: ik_skew_scara
convention: standard
parameters: {L1: 0.35, d1: 0.2, L2: 0.3, a3: 0.05, d4: 0.1}
joints:
  - {type: revolute, a: L1, alpha: 0, d: d1}
  - {type: revolute, a: L2, alpha: 30deg, d: 0}
  - {type: prismatic, a: a3, alpha: -30deg, d: 0, theta: 0}
  - {type: revolute, a: 0, alpha: 0, d: d4}
task_rows: [vx, vy, vz, wz]
