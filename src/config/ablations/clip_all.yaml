# Every TD target clipped to the most its goals can pay (2 where bg != fg, 1 where bg = fg; goal-terminal
# environments), with the environment's own target length. On SnakeMaze5 (with five-step targets,
# n_step5_clip_all.yaml) it held the two seeds where the defaults flip at 1.0; this is the same clip for Dubins
# Hallway's one-step targets. Not in the paper.
her:
  clip_all: true
