# DH06 boundary: lower = upper is a range; the least positive velocity, effort and mass are values
name: arm
convention: standard
units: {length: m, angle: rad}
joints:
  - {type: revolute, a: 0.1, alpha: 0, d: 0, theta: 0, lower: 0.5, upper: 0.5}
  - {type: revolute, a: 0.1, alpha: 0, d: 0, theta: 0, lower: -1, upper: 1, velocity: 1e-12, effort: 1e-12, mass: 1e-12}
