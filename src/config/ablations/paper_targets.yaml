# The paper's TD targets (one step, never clipped), where an environment's YAML sets others (SnakeMaze5 sets
# n_step 5 and her.clip_final, issue 10): the paper-default runs beside the adopted ones.
n_step: 1
her:
  clip_final: false
