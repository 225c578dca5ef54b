# Five fingertips on the points of a grasp, for robots/hand5.urdf (metres, in the palm frame), and a
# light pull towards the middle of every joint's range:
#   robokin ik robots/hand5.urdf --goals robots/examples/hand5_grasp.goals.yaml
goals:
  - {type: position, link: thumb_tip, xyz: [0.0196, 0.0387, 0.1314]}
  - {type: position, link: index_tip, xyz: [0.0691, 0.0280, 0.1497]}
  - {type: position, link: middle_tip, xyz: [0.0818, 0.0110, 0.1405]}
  - {type: position, link: ring_tip, xyz: [0.0767, -0.0076, 0.1338]}
  - {type: position, link: little_tip, xyz: [0.0601, -0.0290, 0.1200]}
  - {type: joint_centre, weight: 0.01}
