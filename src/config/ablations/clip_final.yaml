# The TD target is clipped to 1 where bg = fg (goal-terminal environments): reaching that goal ends the episode with
# reward 1. The probes of issue 10 found SnakeMaze5's critic valuing such states at about 1.8, close to the 2 that
# near pairs bg != fg are worth, and the policy braking before the final goal.
her:
  clip_final: true
  clip_all: false  # only the bg = fg target clipped, also where an environment (SnakeMaze5) clips every target
