# Replay as the paper's Alg. 2 draws it: an episode uniformly, then a step of it (default: uniform over steps).
her:
  sampling: episodes
