name: "arm\n::add-mask::x"
convention: standard
units: {length: m, angle: rad}
joints:
  - {name: "j1\e[31mRED", type: revolute, a: 0, alpha: 0, d: 0, theta: 0}
  - {name: "j2", link: "l2\u009b1m", type: revolute, a: 0.1, alpha: 0, d: 0, theta: 0}
