upper: 1.25
