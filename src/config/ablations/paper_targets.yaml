# The paper's TD targets (one step, never clipped, bootstrapped everywhere but at a terminal goal), where an
# environment's YAML sets others (issue 10: SnakeMaze5 sets n_step 5, her.clip_final and her.clip_all; Dubins
# Hallway ends the target at a stuck car and stores that step once): the paper-default runs beside the adopted ones.
n_step: 1
her:
  clip_final: false
  clip_all: false
absorbing_terminal: false
absorbing_once: false
