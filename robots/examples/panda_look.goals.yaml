# The Panda's flange at a position with its z axis pointing down, its fifth link's z axis looking at
# a point on the table (a soft goal: it shapes the answer, success does not ask it), near the middle
# of its joint ranges:
#   robokin ik robots/panda.urdf --goals robots/examples/panda_look.goals.yaml --format json
goals:
  - {type: position, link: panda_link8, xyz: [0.45, 0.1, 0.35]}
  - {type: direction, link: panda_link8, axis: [0, 0, 1], direction: [0, 0, -1]}
  - {type: look_at, link: panda_link5, axis: [0, 0, 1], target: [0.6, 0.0, 0.0], weight: 0.05, tol_rot: null}
  - {type: joint_centre, weight: 0.05}
