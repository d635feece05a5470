# Modified DH, anchors and aliases, comments, quoted scalars.
name: "mdh_anchors"
convention: modified
gravity: &g [0, 0, -9.81]
links:
  - &link {joint: revolute, a: 0, alpha: 0, d: 0.3, mass: 1, com: [0, 0, 0.1], inertia: &i [0.1, 0.1, 0.05, 0, 0, 0]}
  - {joint: revolute, a: 0.2, alpha: "90 deg", mass: 1, com: [0.1, 0, 0], inertia: *i}
  - *link
tool: {rpy: ["-45deg", 0, pi]}
