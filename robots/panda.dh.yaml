# Franka Emika Panda, 7 DOF, modified (Craig) DH as published by Franka Emika ("Robot and
# interface specifications", Franka Control Interface documentation, frankaemika.github.io):
# a = 0, 0, 0, 0.0825, -0.0825, 0, 0.088 m; d = 0.333, 0, 0.316, 0, 0.384, 0, 0 m;
# alpha = 0, -pi/2, pi/2, pi/2, -pi/2, pi/2, pi/2; the flange at d = 0.107 m along z_7.
# Joint position, velocity and torque limits from the same page. Link masses as identified by
# C. Gaz, M. Cognetti et al., "Dynamic Identification of the Franka Emika Panda Robot", IEEE RA-L
# 2019 (the values of franka_description).
name: panda_dh
source: "Franka Emika, FCI documentation: Robot and interface specifications (Panda)"
convention: modified
units: {length: m, angle: rad}
base_link: panda_link0
tool_link: panda_flange
tool: {xyz: [0, 0, 0.107], rpy: [0, 0, 0]}
joints:
  - {name: panda_joint1, type: revolute, a: 0, alpha: 0, d: 0.333, theta: 0, lower: -2.8973, upper: 2.8973, velocity: 2.1750, effort: 87, mass: 4.970684}
  - {name: panda_joint2, type: revolute, a: 0, alpha: -pi/2, d: 0, theta: 0, lower: -1.7628, upper: 1.7628, velocity: 2.1750, effort: 87, mass: 0.646926}
  - {name: panda_joint3, type: revolute, a: 0, alpha: pi/2, d: 0.316, theta: 0, lower: -2.8973, upper: 2.8973, velocity: 2.1750, effort: 87, mass: 3.228604}
  - {name: panda_joint4, type: revolute, a: 0.0825, alpha: pi/2, d: 0, theta: 0, lower: -3.0718, upper: -0.0698, velocity: 2.1750, effort: 87, mass: 3.587895}
  - {name: panda_joint5, type: revolute, a: -0.0825, alpha: -pi/2, d: 0.384, theta: 0, lower: -2.8973, upper: 2.8973, velocity: 2.6100, effort: 12, mass: 1.225946}
  - {name: panda_joint6, type: revolute, a: 0, alpha: pi/2, d: 0, theta: 0, lower: -0.0175, upper: 3.7525, velocity: 2.6100, effort: 12, mass: 1.666555}
  - {name: panda_joint7, type: revolute, a: 0.088, alpha: pi/2, d: 0, theta: 0, lower: -2.8973, upper: 2.8973, velocity: 2.6100, effort: 12, mass: 0.735522}
