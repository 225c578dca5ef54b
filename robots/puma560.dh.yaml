# PUMA 560 (Unimation), standard (distal) DH, laid out as the lecture's table ("Introduction to
# Robotics", lecture 3, S. Li and J. Zhang, University of Hamburg, 2021: a_i, alpha_i, d_i, theta_i
# with d1, a2, a3, d3, d4, d6 non-zero and the lecture's signs of alpha).
# Sources of the numbers:
#   a2 = 431.8 mm, a3 = -20.32 mm, shoulder offset 149.09 mm, d4 = 433.07 mm, d6 = 56.25 mm:
#     K. S. Fu, R. C. Gonzalez, C. S. G. Lee, "Robotics: Control, Sensing, Vision, and
#     Intelligence", McGraw-Hill 1987, Table 2.2 (the same lengths as J. J. Craig, "Introduction
#     to Robotics", Sec. 3.7). Axes 2 and 3 are parallel (alpha2 = 0), so the shoulder offset can
#     sit in d2 or d3 with the same FK; it is d3 here, as in the lecture and in Craig.
#   d1 = 0.672 m (mounting surface to shoulder axis) and the limits of joints 1, 5, 6:
#     P. Corke, Robotics Toolbox for Python, models/DH/Puma560.py (Corke & Armstrong-Helouvry 1994;
#     limits from Wang & Chen 1991). Joints 2 to 4 have no limits here, because the Toolbox states
#     them for its own zero pose; robokin then uses [-180, 180] deg. Masses of links 2 to 6 from
#     the same file (Armstrong et al.); link 1 has none there ("Armstrong found no value for it"),
#     so it has none here either, and robokin check reports it (MS02).
name: puma560
source: "Fu, Gonzalez & Lee 1987, Table 2.2; d1 and limits from Corke's Robotics Toolbox Puma560"
convention: standard
units: {length: m, angle: deg}
base_link: base_link
tool_link: flange
joints:
  - {name: joint1, link: link1, type: revolute, a: 0, alpha: -90, d: 0.672, theta: 0, lower: -160, upper: 160}
  - {name: joint2, link: link2, type: revolute, a: 0.4318, alpha: 0, d: 0, theta: 0, mass: 17.4}
  - {name: joint3, link: link3, type: revolute, a: -0.02032, alpha: 90, d: 0.14909, theta: 0, mass: 4.8}
  - {name: joint4, link: link4, type: revolute, a: 0, alpha: -90, d: 0.43307, theta: 0, mass: 0.82}
  - {name: joint5, link: link5, type: revolute, a: 0, alpha: 90, d: 0, theta: 0, lower: -100, upper: 100, mass: 0.34}
  - {name: joint6, link: link6, type: revolute, a: 0, alpha: 0, d: 0.05625, theta: 0, lower: -266, upper: 266, mass: 0.09}
