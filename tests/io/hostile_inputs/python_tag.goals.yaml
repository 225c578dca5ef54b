goals:
  - !!python/object/apply:os.system ['touch pwned']
