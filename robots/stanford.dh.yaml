# The Stanford arm (V. Scheinman), standard (distal) DH, with the prismatic joint 3.
# Source: P. Corke, Robotics Toolbox for Python, models/DH/Stanford.py: kinematics from
# "Modelling, Trajectory calculation and Servoing of a computer controlled arm", Stanford AIM-177,
# Figure 2.3; masses from R. P. Paul, "Robot Manipulators: Mathematics, Programming and Control",
# 1981, Tables 6.5 and 6.6; joint 3 travels from 12 in to 50 in.
name: stanford
source: "Corke's Robotics Toolbox Stanford.py (Stanford AIM-177 Fig. 2.3; masses from Paul 1981)"
convention: standard
units: {length: m, angle: deg}
base_link: base_link
tool_link: tool
joints:
  - {name: joint1, type: revolute, a: 0, alpha: -90, d: 0.412, theta: 0, lower: -170, upper: 170, mass: 9.29}
  - {name: joint2, type: revolute, a: 0, alpha: 90, d: 0.154, theta: 0, lower: -170, upper: 170, mass: 5.01}
  - {name: joint3, type: prismatic, a: 0.0203, alpha: 0, d: 0, theta: -90, lower: 0.3048, upper: 1.27, mass: 4.25}
  - {name: joint4, type: revolute, a: 0, alpha: -90, d: 0, theta: 0, lower: -170, upper: 170, mass: 1.08}
  - {name: joint5, type: revolute, a: 0, alpha: 90, d: 0, theta: 0, lower: -90, upper: 90, mass: 0.63}
  - {name: joint6, type: revolute, a: 0, alpha: 0, d: 0, theta: 0, lower: -170, upper: 170, mass: 0.51}
