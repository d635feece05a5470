# A small cylindrical (RPP) robot: a revolute waist, a vertical lift and a radial arm.
# Tilted base and a tool offset, so those transforms are exercised too.
name: cylindrical3
description: Three-joint cylindrical robot (revolute, prismatic, prismatic)
convention: standard
gravity: [0, 0, 1e200]
base: {xyz: [0.1, -0.2, 0.5], rpy: [0.05, -0.1, "30 deg"]}
tool: {xyz: [0, 0, 0.1]}
links:
  - {name: column, joint: revolute, d: 0.3, mass: 8.0, com: [0, 0, -0.15], inertia: [0.12, 0.12, 0.04, 0, 0, 0],
     motor: {Jm: 150e-6, G: 80}, limits: {q: ["-pi", "pi"], qd: 2.0, qdd: 8.0, torque: 80}}
  - {name: lift, joint: prismatic, theta: "90 deg", alpha: "90 deg", d: 0.2, mass: 4.0, com: [0, 0.05, -0.1],
     inertia: [0.05, 0.04, 0.02, 0.001, 0, 0], motor: {Jm: 80e-6, G: 600},
     limits: {q: [0.0, 0.8], qd: 0.6, qdd: 4.0, torque: 300}}
  - {name: reach, joint: prismatic, mass: 2.0, com: [0, 0, -0.25], inertia: [0.04, 0.04, 0.002, 0, 0, 0],
     motor: {Jm: 40e-6, G: 400}, limits: {q: [0.1, 0.6], qd: 0.8, qdd: 6.0, torque: 150}}
