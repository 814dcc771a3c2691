# An action for the state with the same episode and step id.
uint32 episode
uint32 step
float32[] values           # in [-1, 1]
