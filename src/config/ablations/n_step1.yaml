# One-step TD targets (the paper's) with every other setting of the environment kept. On SnakeMaze5 the clips stay
# on (her.clip_final, her.clip_all), which bind the two-goal agents only: for SAC+HER and SAC+HER+SEQ this file is
# paper_targets.yaml (docs/results/snake_maze5_sac_her_n_step1.md: the same runs step for step), for GCP agents it
# tells the five steps' part from the clips'.
n_step: 1
