name: arm  # expect DH01
units: {length: m, angle: rad}
joints:
  - {type: revolute, a: 0.3, alpha: 0, d: 0, theta: 0, lower: -1.5, upper: 1.5}
