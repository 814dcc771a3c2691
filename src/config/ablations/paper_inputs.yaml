# The networks see (s, bg, fg) only, as in the paper (default: also bg - ag and fg - ag for absolute goals).
goal_deltas: false
