# DH02 boundary: alpha 1e-7 above 2 pi
name: arm
convention: standard
units: {length: m}
joints:
  - {type: revolute, a: 0, alpha: 0, d: 0.2, theta: 0}
  - {type: revolute, a: 0, alpha: -6.2831854071795865, d: 0.2, theta: 0}  # expect DH02
