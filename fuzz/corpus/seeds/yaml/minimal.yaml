name: slider
convention: standard
links:
  - joint: prismatic
    d: 0.25
