# DH02 boundary: a revolute upper limit 1e-7 above 4 pi
name: arm
convention: standard
units: {length: m}
joints:
  - {type: revolute, a: 0, alpha: 0, d: 0, theta: 0, lower: 0, upper: 12.566370714359172}  # expect DH02
