# srs7: a 7-DOF S-R-S arm laid out like the KUKA LBR iiwa 7 R800 (written here, not KUKA's model):
# axes 1, 2, 3 meet in the shoulder, axes 5, 6, 7 in the wrist, joint 4 is the elbow. The lecture
# lists such arms (KUKA LWR, Mitsubishi PA10) as designed for closed forms: freezing one joint
# (IKFast's free parameter) leaves a 6R chain with a spherical wrist and two intersecting axes.
# Standard (distal) DH with the iiwa 7 R800's published lengths: base to shoulder 0.340 m, shoulder
# to elbow 0.400 m, elbow to wrist 0.400 m, wrist to flange 0.126 m; the joint ranges are those of
# its data sheet (+-170, +-120, +-170, +-120, +-170, +-120, +-175 deg) and so are the speeds
# (98, 98, 100, 130, 140, 180, 180 deg/s) and the torques (176, 176, 110, 110, 110, 40, 40 N m).
# The link masses are representative values (about 3.5 kg per link, 2.2 to 3.1 kg for the wrist),
# not identified ones.
name: srs7
source: "iiwa-like S-R-S layout; lengths, ranges, speeds and torques of the KUKA LBR iiwa 7 R800 data sheet"
convention: standard
units: {length: m, angle: deg}
base_link: base_link
tool_link: flange
joints:
  - {name: joint1, type: revolute, a: 0, alpha: -90, d: 0.34, theta: 0, lower: -170, upper: 170, velocity: 98, effort: 176, mass: 3.5}
  - {name: joint2, type: revolute, a: 0, alpha: 90, d: 0, theta: 0, lower: -120, upper: 120, velocity: 98, effort: 176, mass: 3.5}
  - {name: joint3, type: revolute, a: 0, alpha: 90, d: 0.4, theta: 0, lower: -170, upper: 170, velocity: 100, effort: 110, mass: 4.0}
  - {name: joint4, type: revolute, a: 0, alpha: -90, d: 0, theta: 0, lower: -120, upper: 120, velocity: 130, effort: 110, mass: 3.5}
  - {name: joint5, type: revolute, a: 0, alpha: -90, d: 0.4, theta: 0, lower: -170, upper: 170, velocity: 140, effort: 110, mass: 2.2}
  - {name: joint6, type: revolute, a: 0, alpha: 90, d: 0, theta: 0, lower: -120, upper: 120, velocity: 180, effort: 40, mass: 2.3}
  - {name: joint7, type: revolute, a: 0, alpha: 0, d: 0.126, theta: 0, lower: -175, upper: 175, velocity: 180, effort: 40, mass: 3.1}
