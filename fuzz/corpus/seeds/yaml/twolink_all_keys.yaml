name: twolink
description: every key of the format, block style
convention: standard
gravity: [0, 0, -9.81]
base: {xyz: [0, 0, 0.5], rpy: [0, 0, "90 deg"]}
tool: {xyz: [0, 0, 0.1]}
links:
  - name: upper
    joint: revolute
    a: 0.5
    alpha: 0
    d: 0
    theta: 0
    mass: 2.0
    com: [0.1, 0, 0]
    inertia: [0.01, 0.02, 0.03, 0, 0, 0]
    motor: {Jm: 200e-6, G: 50, Km: 0.2, Rm: 4, Lm: 2e-3, Ki: -0.9, imax: 8, vmax: 40, encoder: 1000}
    friction: {viscous: {pos: 1.0e-3, neg: 1.2e-3}, coulomb: {pos: 0.1, neg: -0.1}, stiction: {pos: 0.2, neg: -0.2}}
    limits: {q: ["-90 deg", "90 deg"], qd: 2, qdd: 10, torque: 20}
  - name: lower
    joint: prismatic
    a: 0.4
    alpha: "-pi/2"
    d: 0
    theta: "3*pi/4"
    mass: 1.0
    com: [0.2, 0, 0]
    inertia: [[0.01, 0, 0], [0, 0.01, 0], [0, 0, 0.01]]
    motor: {Jm: 100e-6, G: 30}
    friction: {B: 1.0e-3, Tc: [0.1, -0.1]}
    limits: {q: [-1.5, 1.5], qd: 3}
payload: {mass: 0.4, com: [0, 0, 0.05], inertia: [1e-3, 1e-3, 1e-3, 0, 0, 0]}
cull: {default: 0.05, joints: {2: 0.01}}
