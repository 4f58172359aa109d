# base_tool: an arm on a tilted mount with a tool offset (issue 12): base and tool frames with
# exact constants (30deg, -pi/2, 45deg, 150deg, 0.3 rad) and parameters, modified DH, one
# prismatic joint. Test-only: generated code, the runtime reference and KDL must all apply both
# frames, and det J must be that of the arm without them.
name: base_tool
convention: modified
parameters: {d1: 0.3, a2: 0.4, mount: 0.05, tool_length: 0.15}
base: {xyz: [0.1, -0.25, mount], rpy: [30deg, -pi/2, 0.3]}
tool: {xyz: [0, 0.05, tool_length], rpy: [45deg, 0, 150deg]}
joints:
  - {type: revolute, d: d1}
  - {type: revolute, alpha: -90deg}
  - {type: prismatic, a: a2, alpha: 90deg, limits: [0.1, 0.6]}
  - {type: revolute, alpha: -90deg}
  - {type: revolute, alpha: 90deg}
  - {type: revolute, alpha: -90deg}
task_rows: [vx, vy, vz, wx, wy, wz]
