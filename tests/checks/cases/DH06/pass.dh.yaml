name: arm
convention: standard
units: {length: m, angle: rad}
joints:
  - {type: revolute, a: 0, alpha: 0, d: 0, theta: 0, lower: -1.5, upper: 1.5}
