name: bad
convention: standard
links:
  - joint: revolute
    mass: -1.0
