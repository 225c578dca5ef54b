name: arm
convention: standard
joints:
  - {type: revolute, a: 0, alpha: 90, d: 0.2, theta: 0}  # expect DH02
