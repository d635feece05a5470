# The Puma 560 of robots/puma560.yaml on a floating base (a massless frame 0; so M is
# singular — the base turning about z0 against joint 1 moves no mass — and only the torque
# and identification families are used): tests/floating.rs checks the emitted friction
# columns of a floating base with it, the Puma's being directional.
# Unimation Puma 560, from Corke, "Visual Control of Robots" (1996), chapter 2, and the
# consensus parameter set of Corke & Armstrong-Helouvry (ICRA 1994). Every number's source
# is in ../shared/spec/puma560.md (book tables 2.1, 2.3-2.4, 2.7-2.9, 2.12-2.16, 2.21).
name: puma560
description: >-
  Unimation Puma 560: standard DH (Table 2.1), consensus rigid-body set (Tables 2.3, 2.4, 2.7),
  drive train with wrist cross-coupling (eqs. 2.38-2.40, 2.58), friction (Table 2.12),
  motor and amplifier data (section 2.3), performance limits (Table 2.21).
convention: standard
gravity: [0, 0, -9.81]
base: floating
links:
  - name: waist
    joint: revolute
    a: 0
    alpha: "90 deg"
    d: 0
    mass: 0            # Armstrong's 0.35 is the inertia about the link frame (Table 2.7 footnote)
    com: [0, 0, 0]
    inertia: [0, 0.35, 0, 0, 0, 0]
    motor: {Jm: 200e-6, G: -62.6111, Km: 0.22, Rm: 4.5, Lm: 2.83e-3, Ki: -0.883, imax: 8.83, vmax: 38.9, encoder: 1000}
    friction:
      viscous:  {pos: 1.46e-3, neg: 1.49e-3}
      coulomb:  {pos: 0.435, neg: -0.395}
      stiction: {pos: 0.569, neg: -0.588}
    limits: {q: ["-160 deg", "160 deg"], qd: 1.92, qdd: 13, torque: 56}
  - name: shoulder
    joint: revolute
    a: 0.4318
    alpha: 0
    d: 0
    mass: 17.4
    com: [-0.3638, 0.006, 0.2275]
    inertia: [0.130, 0.524, 0.539, 0, 0, 0]
    motor: {Jm: 200e-6, G: 107.815, Km: 0.22, Rm: 4.5, Lm: 2.83e-3, Ki: -0.877, imax: 8.77, vmax: 41.5, encoder: 1000}
    friction:
      viscous:  {pos: 0.928e-3, neg: 0.705e-3}
      coulomb:  {pos: 0.126, neg: -70.9e-3}
      stiction: {pos: 0.141, neg: -95.1e-3}
    limits: {q: ["-45 deg", "225 deg"], qd: 1.51, qdd: 30, torque: 97}
  - name: elbow
    joint: revolute
    a: 0.0203
    alpha: "-90 deg"
    d: 0.15005
    mass: 4.8
    com: [-0.0203, -0.0141, 0.070]
    inertia: [0.066, 0.086, 0.0125, 0, 0, 0]
    motor: {Jm: 200e-6, G: -53.7063, Km: 0.22, Rm: 4.5, Lm: 2.83e-3, Ki: -0.874, imax: 8.74, vmax: 35.2, encoder: 1000}
    friction:
      viscous:  {pos: 1.78e-3, neg: 0.972e-3}
      coulomb:  {pos: 0.105, neg: -0.132}
      stiction: {pos: 0.164, neg: -0.158}
    limits: {q: ["-225 deg", "45 deg"], qd: 2.40, qdd: 55, torque: 52}
  - name: wrist_roll
    joint: revolute
    a: 0
    alpha: "90 deg"
    d: 0.4318
    mass: 0.82
    com: [0, 0.019, 0]
    inertia: [1.8e-3, 1.3e-3, 1.8e-3, 0, 0, 0]
    motor: {Jm: 33e-6, G: 76.0364, Km: 0.0534, Rm: 5.1, Lm: 0.83e-3, Ki: -0.442, imax: 4.42, vmax: 25.3, encoder: 1000}
    friction:
      viscous:  {pos: 64.4e-6, neg: 77.9e-6}
      coulomb:  {pos: 11.2e-3, neg: -16.9e-3}
      stiction: {pos: 14.7e-3, neg: -21.8e-3}
    limits: {q: ["-110 deg", "170 deg"], qd: 5.34, qdd: 49, torque: 10}
  - name: wrist_pitch
    joint: revolute
    a: 0
    alpha: "-90 deg"
    d: 0
    mass: 0.34
    com: [0, 0, 0]
    inertia: [0.30e-3, 0.40e-3, 0.30e-3, 0, 0, 0]
    motor: {Jm: 33e-6, G: 71.923, Km: 0.0534, Rm: 5.1, Lm: 0.83e-3, Ki: -0.442, imax: 4.42, vmax: 23.7, encoder: 1000}
    friction:
      viscous:  {pos: 93.4e-6, neg: 71.8e-6}
      coulomb:  {pos: 9.26e-3, neg: -14.5e-3}
      stiction: {pos: 5.72e-3, neg: -13.1e-3}
    limits: {q: ["-100 deg", "100 deg"], qd: 5.09, qdd: 55, torque: 10}
  - name: wrist_yaw
    joint: revolute
    a: 0
    alpha: 0
    d: 0
    mass: 0.09
    com: [0, 0, 0.032]
    inertia: [0.15e-3, 0.15e-3, 0.04e-3, 0, 0, 0]
    # Joint 6's encoder runs divide-by-two: 500 effective counts per motor revolution.
    motor: {Jm: 33e-6, G: 76.686, Km: 0.0534, Rm: 5.1, Lm: 0.83e-3, Ki: -0.449, imax: 4.49, vmax: 25.6, encoder: 500}
    friction:
      viscous:  {pos: 40.3e-6, neg: 33.1e-6}
      coulomb:  {pos: 3.96e-3, neg: -10.5e-3}
      stiction: {pos: 5.44e-3, neg: -9.21e-3}
    limits: {q: ["-266 deg", "266 deg"], qd: 5.74, qdd: 48, torque: 10}
# Wrist cross-coupling (eq. 2.39), fixed by eq. 2.58: a unit link-6 torque needs motor
# torques (0, 0, 0, 0.000138, 0.002510, 0.013040) N.m.
coupling: {G45: 0.0, G46: -0.01049, G56: -0.1805}
cull: {default: 0.05, joints: {2: 0.01}}
