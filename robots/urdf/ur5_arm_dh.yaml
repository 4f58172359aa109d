# ur5_arm_dh: converted from robots/urdf/ur5_arm.urdf by kinegen convert (chain 'base_link' to
#   'tool0'). Standard DH: T_i = Rz(theta) Tz(d) Tx(a) Rx(alpha); base: the URDF's base link to
#   frame 0; tool: frame 6 to the tip link. The joint variables are the URDF's.
# Read exactly (snapped within 1e-09):
#   joint 'shoulder_lift_joint' <origin> rpy[1] = 1.5707963267948966 -> pi/2
#   joint 'wrist_1_joint' <origin> rpy[1] = 1.5707963267948966 -> pi/2
#   joint 'wrist_3_link-tool0_fixed_joint' <origin> rpy[0] = -1.5707963267948966 -> -pi/2
# Free choices:
#   frame 0 (free): z along the axis of joint 1, origin the point of it nearest the base link's
#     origin, x the base link's x (y where x is along the axis) made perpendicular
#   axes 1 and 2 (shoulder_pan_joint, shoulder_lift_joint) intersect: the sign of x1 is free (chose
#     -axis 1 x axis 2, theta1 within +-90deg)
#   axes 2 and 3 (shoulder_lift_joint, elbow_joint) are parallel: d2 is free (chose 0)
#   axes 3 and 4 (elbow_joint, wrist_1_joint) are parallel: d3 is free (chose 0)
#   axes 4 and 5 (wrist_1_joint, wrist_2_joint) intersect: the sign of x4 is free (chose -axis 4 x
#     axis 5, theta4 within +-90deg)
#   axes 5 and 6 (wrist_2_joint, wrist_3_joint) intersect: the sign of x5 is free (chose +axis 5 x
#     axis 6, theta5 within +-90deg)
#   frame 6 (free): z along the axis of joint 6, origin the point of it nearest the tip's origin, x
#     the tip's x (y where x is along the axis) made perpendicular
# Every value is exact.
# Limits:
#   joint 1 (shoulder_pan_joint) lower: -6.283185307179586 rounded
#   joint 1 (shoulder_pan_joint) upper: 6.283185307179586 rounded
#   joint 2 (shoulder_lift_joint) lower: -6.283185307179586 rounded
#   joint 2 (shoulder_lift_joint) upper: 6.283185307179586 rounded
#   joint 3 (elbow_joint) lower: -3.141592653589793 rounded
#   joint 3 (elbow_joint) upper: 3.141592653589793 rounded
#   joint 4 (wrist_1_joint) lower: -6.283185307179586 rounded
#   joint 4 (wrist_1_joint) upper: 6.283185307179586 rounded
#   joint 5 (wrist_2_joint) lower: -6.283185307179586 rounded
#   joint 5 (wrist_2_joint) upper: 6.283185307179586 rounded
#   joint 6 (wrist_3_joint) lower: -6.283185307179586 rounded
#   joint 6 (wrist_3_joint) upper: 6.283185307179586 rounded
# residual against the URDF over 200 random configurations (seed 1): max |FK difference| 2.98e-19,
#   max |J difference| 1.36e-19
# exact: every value was derived exactly
name: ur5_arm_dh
convention: standard
joints:
  - {name: shoulder_pan_joint, type: revolute, a: 0, alpha: -90deg, d: 0.089159, theta: 0, limits: [-6.28318530717959, 6.28318530717959]}
  - {name: shoulder_lift_joint, type: revolute, a: 0.425, alpha: 0, d: 0, theta: 0, limits: [-6.28318530717959, 6.28318530717959]}
  - {name: elbow_joint, type: revolute, a: 0.39225, alpha: 0, d: 0, theta: 0, limits: [-3.14159265358979, 3.14159265358979]}
  - {name: wrist_1_joint, type: revolute, a: 0, alpha: -90deg, d: 0.10915, theta: 0, limits: [-6.28318530717959, 6.28318530717959]}
  - {name: wrist_2_joint, type: revolute, a: 0, alpha: 90deg, d: 0.09465, theta: 0, limits: [-6.28318530717959, 6.28318530717959]}
  - {name: wrist_3_joint, type: revolute, a: 0, alpha: 0, d: 0.0823, theta: 180deg, limits: [-6.28318530717959, 6.28318530717959]}
base: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
tool: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
