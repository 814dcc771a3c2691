ball:
  radius: 0.1
  mass: 4.19
