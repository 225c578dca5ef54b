name: arm
convention: standard
units: {length: m, angle: deg}
joints:
  - {type: revolute, a: 0, alpha: 90, d: 0.2, theta: 0}
