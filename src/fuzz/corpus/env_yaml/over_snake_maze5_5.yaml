dynamics:
  max_speed: 5
