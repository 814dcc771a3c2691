# SnakeMaze5 with D4RL's point-maze ball: radius 0.1, density 1000 (4.19 kg); default radius 0.25, 1 kg.
env_config:
  ball:
    radius: 0.1
    mass: 4.19
