# Three-step TD targets (n_step: 3): the rewards of three stored steps, with eq. 5's goal switches inside, then
# gamma^3 V. The probes of issue 10 found SnakeMaze5 balls stalled at rest, valued at about 2.4 by the critic where no
# reward follows: a state that loops onto itself loses value only by a factor gamma (0.99) per target update, gamma^3
# with three steps. Not in the paper (one-step SAC targets).
n_step: 3
