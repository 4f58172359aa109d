# rx90: Staubli RX-90, six revolute joints, modified DH (Craig): a row holds
# a_{i-1}, alpha_{i-1}, theta_i, d_i.
# Source: W. Khalil & E. Dombre, "Modeling, Identification and Control of
# Robots", geometric parameters of the Staubli RX-90 (D3 = RL4 = 0.45 m);
# Khalil's d_j / r_j are Craig's a_{j-1} / d_j.
name: rx90
convention: modified
parameters:
  D3: 0.45
  RL4: 0.45
joints:
  - {type: revolute, a: 0, alpha: 0, d: 0, theta: 0}
  - {type: revolute, a: 0, alpha: -90deg, d: 0, theta: 0}
  - {type: revolute, a: D3, alpha: 0, d: 0, theta: 0}
  - {type: revolute, a: 0, alpha: 90deg, d: RL4, theta: 0}
  - {type: revolute, a: 0, alpha: -90deg, d: 0, theta: 0}
  - {type: revolute, a: 0, alpha: 90deg, d: 0, theta: 0}
