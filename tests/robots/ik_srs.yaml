# ik_srs: a seven-joint S-R-S arm (test-only), iiwa-like but with every length and elbow offset a
# parameter: axes 1-3 meet (a1 = a2 = d2 = 0), axes 5-7 meet (a5 = a6 = d6 = 0). The
# free-joint IK test draws random arms of this kind through Params; with joint 3 free the other
# six have a spherical wrist at the end and axes 1 and 2 meeting. The twists stay +-90deg: as
# parameters they make the analysis `generate` runs take 15 s instead of 0.5 s.
name: ik_srs
convention: standard
parameters: {d1: 0.34, d3: 0.4, a3: 0.05, d4: 0.03, a4: -0.04, d5: 0.38, d7: 0.12}
joints:
  - {type: revolute, a: 0, alpha: -90deg, d: d1}
  - {type: revolute, a: 0, alpha: 90deg, d: 0}
  - {type: revolute, a: a3, alpha: 90deg, d: d3}
  - {type: revolute, a: a4, alpha: -90deg, d: d4}
  - {type: revolute, a: 0, alpha: -90deg, d: d5}
  - {type: revolute, a: 0, alpha: 90deg, d: 0}
  - {type: revolute, a: 0, alpha: 0, d: d7}
