robot: this is YAML, not a URDF
links: [base]
