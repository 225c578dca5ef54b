# DH06 boundary: lower above upper by 1e-9; zero and the least negative velocity, effort, mass
name: arm
convention: standard
units: {length: m, angle: rad}
joints:
  - {type: revolute, a: 0.1, alpha: 0, d: 0, theta: 0, lower: 0.500000001, upper: 0.5}  # expect DH06
  - {type: revolute, a: 0.1, alpha: 0, d: 0, theta: 0, velocity: 0}  # expect DH06
  - {type: revolute, a: 0.1, alpha: 0, d: 0, theta: 0, effort: -0.0}  # expect DH06
  - {type: revolute, a: 0.1, alpha: 0, d: 0, theta: 0, mass: -1e-12}  # expect DH06
