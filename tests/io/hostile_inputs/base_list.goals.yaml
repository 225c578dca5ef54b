goals:
  - {type: position, link: panda_link8, base: [panda_link0], xyz: [0.4, 0, 0.5]}
