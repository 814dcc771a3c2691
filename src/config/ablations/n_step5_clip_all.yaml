# Five-step TD targets with every target clipped to the most its goals can pay (2 where bg != fg, 1 where bg = fg;
# HER's clipping to the possible returns). The probes of issue 10 found the critic at about 2.4 where a SnakeMaze5
# ball stalled (one-step targets); five-step targets with only the bg = fg clip held 1.0 on four of the first six
# seeds. Neither is in the paper.
n_step: 5
her:
  clip_all: true
