name: arm
convention: standard
units: {length: m, angle: rad}
joints: []  # expect DH05
