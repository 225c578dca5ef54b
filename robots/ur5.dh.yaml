# Universal Robots UR5, standard (distal) DH as published by Universal Robots ("DH parameters for
# calculations of kinematics and dynamics", universal-robots.com): d1 = 0.089159, a2 = -0.425,
# a3 = -0.39225, d4 = 0.10915, d5 = 0.09465, d6 = 0.0823 m; alpha = 90, 0, 0, 90, -90, 0 deg;
# link masses 3.7, 8.393, 2.275, 1.219, 1.219, 0.1879 kg from the same page.
# Limits +-360 deg and 180 deg/s (UR5 data sheet); efforts 150 and 28 N m as in ROS-Industrial's
# ur_description.
name: ur5
source: "Universal Robots, DH parameters for calculations of kinematics and dynamics (UR5)"
convention: standard
units: {length: m, angle: deg}
base_link: base_link
tool_link: flange
joints:
  - {name: shoulder_pan_joint, type: revolute, a: 0, alpha: 90, d: 0.089159, theta: 0, lower: -360, upper: 360, velocity: 180, effort: 150, mass: 3.7}
  - {name: shoulder_lift_joint, type: revolute, a: -0.425, alpha: 0, d: 0, theta: 0, lower: -360, upper: 360, velocity: 180, effort: 150, mass: 8.393}
  - {name: elbow_joint, type: revolute, a: -0.39225, alpha: 0, d: 0, theta: 0, lower: -360, upper: 360, velocity: 180, effort: 150, mass: 2.275}
  - {name: wrist_1_joint, type: revolute, a: 0, alpha: 90, d: 0.10915, theta: 0, lower: -360, upper: 360, velocity: 180, effort: 28, mass: 1.219}
  - {name: wrist_2_joint, type: revolute, a: 0, alpha: -90, d: 0.09465, theta: 0, lower: -360, upper: 360, velocity: 180, effort: 28, mass: 1.219}
  - {name: wrist_3_joint, type: revolute, a: 0, alpha: 0, d: 0.0823, theta: 0, lower: -360, upper: 360, velocity: 180, effort: 28, mass: 0.1879}
