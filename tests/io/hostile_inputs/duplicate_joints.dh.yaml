convention: standard
joints:
  - {a: 0.3, alpha: 0, d: 0, theta: 0}
joints:
  - {a: 0.2, alpha: 0, d: 0, theta: 0}
