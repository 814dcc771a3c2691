# Five-step TD targets (n_step: 5: the rewards of five stored steps, with eq. 5's goal switches inside, then
# gamma^5 V) together with the target clipped to 1 where bg = fg. The probes of issue 10 found SnakeMaze5 balls
# stalled at rest, valued above any return two goals can pay; a state that loops onto itself loses such a value only
# by gamma (0.99) per target update with one-step targets, by gamma^5 with five. Neither is in the paper.
n_step: 5
her:
  clip_final: true
  clip_all: false  # only the bg = fg target clipped, also where an environment (SnakeMaze5) clips every target
