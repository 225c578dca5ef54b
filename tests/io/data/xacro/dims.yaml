# dimensions read by arm.urdf.xacro through xacro.load_yaml
link2:
  length: 0.3
effort: 25.0
limit_deg: 120
