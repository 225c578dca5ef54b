goals: position panda_link8 0.4 0 0.5
