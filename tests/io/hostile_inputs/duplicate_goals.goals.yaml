goals:
  - {type: position, link: panda_link8, xyz: [0.4, 0, 0.5]}
goals:
  - {type: joint_centre}
