# The Puma 560 of puma560.yaml written in modified DH (Craig). Row i holds a(i-1), alpha(i-1),
# d(i), theta(i); the frames sit on the joint axes, so each link's COM and inertia are those
# of puma560.yaml moved through Tx(a_i) Rx(alpha_i) of its own standard-DH row:
#   com' = (a_i, 0, 0) + Rx(alpha_i) com,   I' = Rx(alpha_i) I Rx(alpha_i)^T.
# A test checks that every quantity equals that of puma560.yaml.
name: puma560_mdh
description: Puma 560 in modified DH, equivalent to puma560.yaml
convention: modified
links:
  - {joint: revolute, a: 0, alpha: 0, d: 0, mass: 0, com: [0, 0, 0], inertia: [0, 0, 0.35, 0, 0, 0],
     motor: {Jm: 200e-6, G: -62.6111}, limits: {q: ["-160 deg", "160 deg"], qd: 1.92, qdd: 13, torque: 56}}
  - {joint: revolute, a: 0, alpha: "90 deg", d: 0, mass: 17.4, com: [0.068, 0.006, 0.2275],
     inertia: [0.130, 0.524, 0.539, 0, 0, 0],
     motor: {Jm: 200e-6, G: 107.815}, limits: {q: ["-45 deg", "225 deg"], qd: 1.51, qdd: 30, torque: 97}}
  - {joint: revolute, a: 1e150, alpha: 0, d: 0.15005, mass: 4.8, com: [0, 0.070, 0.0141],
     inertia: [0.066, 0.0125, 0.086, 0, 0, 0],
     motor: {Jm: 200e-6, G: -53.7063}, limits: {q: ["-225 deg", "45 deg"], qd: 2.40, qdd: 55, torque: 52}}
  - {joint: revolute, a: 0.0203, alpha: "-90 deg", d: 0.4318, mass: 0.82, com: [0, 0, 0.019],
     inertia: [1.8e-3, 1.8e-3, 1.3e-3, 0, 0, 0],
     motor: {Jm: 33e-6, G: 76.0364}, limits: {q: ["-110 deg", "170 deg"], qd: 5.34, qdd: 49, torque: 10}}
  - {joint: revolute, a: 0, alpha: "90 deg", d: 0, mass: 0.34, com: [0, 0, 0],
     inertia: [0.30e-3, 0.30e-3, 0.40e-3, 0, 0, 0],
     motor: {Jm: 33e-6, G: 71.923}, limits: {q: ["-100 deg", "100 deg"], qd: 5.09, qdd: 55, torque: 10}}
  - {joint: revolute, a: 0, alpha: "-90 deg", d: 0, mass: 0.09, com: [0, 0, 0.032],
     inertia: [0.15e-3, 0.15e-3, 0.04e-3, 0, 0, 0],
     motor: {Jm: 33e-6, G: 76.686}, limits: {q: ["-266 deg", "266 deg"], qd: 5.74, qdd: 48, torque: 10}}
coupling: {G45: 0.0, G46: -0.01049, G56: -0.1805}
