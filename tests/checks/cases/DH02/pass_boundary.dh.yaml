# DH02 boundary: no angle unit, so radians; every value is at most 2 pi (angles) or 4 pi (revolute
# limits), so none looks like degrees. A prismatic row's limits are lengths.
name: arm
convention: standard
units: {length: m}
joints:
  - {type: revolute, a: 0, alpha: 6.283185207179586, d: 0.2, theta: -6.283185207179586}
  - {type: revolute, a: 0, alpha: 0, d: 0, theta: 0, lower: -12.566370514359173, upper: 12.566370514359173}
  - {type: prismatic, a: 0, alpha: 0, d: 0, theta: 0, lower: 0, upper: 20}
