# The planar 3-DOF (RRR) arm of the lecture "Introduction to Robotics", lecture 3 (S. Li and
# J. Zhang, University of Hamburg, 2021), slide "Example: a planar 3 DOF manipulator", modified
# (Craig) DH: alpha_{i-1} = 0, a_0 = 0, a_1 = l1, a_2 = l2, d_i = 0.
# Lengths l1 = 0.5 m, l2 = 0.4 m, the 0.1 m tool along x_3, the limits and the masses are those of
# robots/planar3r.urdf, so that both describe the same arm:
#   T_base_tool = [C123 -S123 0 l1 C1 + l2 C12 + 0.1 C123; S123 C123 0 l1 S1 + l2 S12 + 0.1 S123; 0 0 1 0]
name: planar3r_dh
source: "lecture 3 (Li, Zhang, Univ. Hamburg 2021), planar 3 DOF example; l1 = 0.5 m, l2 = 0.4 m"
convention: modified
units: {length: m, angle: deg}
base_link: base_link
tool_link: tool
tool: {xyz: [0.1, 0, 0], rpy: [0, 0, 0]}
joints:
  - {name: joint1, link: link1, type: revolute, a: 0, alpha: 0, d: 0, theta: 0, lower: -170, upper: 170, mass: 2}
  - {name: joint2, link: link2, type: revolute, a: 0.5, alpha: 0, d: 0, theta: 0, lower: -150, upper: 150, mass: 1.4}
  - {name: joint3, link: link3, type: revolute, a: 0.4, alpha: 0, d: 0, theta: 0, lower: -170, upper: 170, mass: 0.4}
