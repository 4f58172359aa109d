# panda_arm_dh: converted from robots/urdf/panda_arm.urdf by kinegen convert (chain 'panda_link0' to
#   'panda_hand_tcp'). Standard DH: T_i = Rz(theta) Tz(d) Tx(a) Rx(alpha); base: the URDF's base
#   link to frame 0; tool: frame 7 to the tip link. The joint variables are the URDF's.
# Read exactly (snapped within 1e-09):
#   joint 'panda_joint2' <origin> rpy[0] = -1.5707963267948966 -> -pi/2
#   joint 'panda_joint3' <origin> rpy[0] = 1.5707963267948966 -> pi/2
#   joint 'panda_joint4' <origin> rpy[0] = 1.5707963267948966 -> pi/2
#   joint 'panda_joint5' <origin> rpy[0] = -1.5707963267948966 -> -pi/2
#   joint 'panda_joint6' <origin> rpy[0] = 1.5707963267948966 -> pi/2
#   joint 'panda_joint7' <origin> rpy[0] = 1.5707963267948966 -> pi/2
#   joint 'panda_hand_joint' <origin> rpy[2] = -0.7853981633974483 -> -pi/4
# Free choices:
#   frame 0 (free): z along the axis of joint 1, origin the point of it nearest the base link's
#     origin, x the base link's x (y where x is along the axis) made perpendicular
#   axes 1 and 2 (panda_joint1, panda_joint2) intersect: the sign of x1 is free (chose -axis 1 x
#     axis 2, theta1 within +-90deg)
#   axes 2 and 3 (panda_joint2, panda_joint3) intersect: the sign of x2 is free (chose +axis 2 x
#     axis 3, theta2 within +-90deg)
#   axes 5 and 6 (panda_joint5, panda_joint6) intersect: the sign of x5 is free (chose -axis 5 x
#     axis 6, theta5 within +-90deg)
#   frame 7 (free): z along the axis of joint 7, origin the point of it nearest the tip's origin, x
#     the tip's x (y where x is along the axis) made perpendicular
# Every value is exact.
# residual against the URDF over 200 random configurations (seed 1): max |FK difference| 3.52e-19,
#   max |J difference| 2.98e-19
# exact: every value was derived exactly
name: panda_arm_dh
convention: standard
joints:
  - {name: panda_joint1, type: revolute, a: 0, alpha: -90deg, d: 0.333, theta: 0, limits: [-2.8973, 2.8973]}
  - {name: panda_joint2, type: revolute, a: 0, alpha: 90deg, d: 0, theta: 0, limits: [-1.7628, 1.7628]}
  - {name: panda_joint3, type: revolute, a: 0.0825, alpha: 90deg, d: 0.316, theta: 0, limits: [-2.8973, 2.8973]}
  - {name: panda_joint4, type: revolute, a: 0.0825, alpha: 90deg, d: 0, theta: 180deg, limits: [-3.0718, -0.0698]}
  - {name: panda_joint5, type: revolute, a: 0, alpha: -90deg, d: 0.384, theta: 0, limits: [-2.8973, 2.8973]}
  - {name: panda_joint6, type: revolute, a: 0.088, alpha: 90deg, d: 0, theta: 180deg, limits: [-0.0175, 3.7525]}
  - {name: panda_joint7, type: revolute, a: 0, alpha: 0, d: 0.2104, theta: -45deg, limits: [-2.8973, 2.8973]}
base: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
tool: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
