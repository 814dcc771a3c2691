# SnakeMaze5 with each action held for 2 MuJoCo steps (0.02 s per environment step; goals still checked after each
# MuJoCo step): from rest one action moves the ball 4 times as far, so actions differ more in value.
env_config:
  dynamics:
    substeps: 2
