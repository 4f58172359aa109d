# angle_params: the arm of issue 19 item 1, a twist and a joint offset given as parameters
# (alpha: tw, alpha: -tw; theta: th, theta: -th) beside link-length parameters. Test-only: the
# generated code must take these angles from Params at run time, not bake in their defaults.
name: angle_params
convention: standard
parameters: {tw: 0.7, th: 0.3, a1: 0.2, a2: 0.3, a3: 0.25}
joints:
  - {type: revolute, a: a1, alpha: tw, theta: th}
  - {type: revolute, a: a2, alpha: -tw}
  - {type: revolute, a: a3, theta: -th}
task_rows: [vx, vy, vz]
