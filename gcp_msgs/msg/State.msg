# One simulator state, published on `state` after every reset and every step.
Header header              # stamp: simulation time
uint32 episode
uint32 step                # 0 after a reset; an action for this state must carry the same step id
float32[] observation
float32[] achieved_goal    # phi(s)
float32[] env_goal         # the environment's final goal
bool terminal              # the environment's own episode end (its goal reached, or a failure)
bool truncated             # time limit reached; never stops bootstrapping
bool absorbing             # no later action moves the agent before the episode ends (a car stuck on a wall)
float32 reward             # reward w.r.t. the environment's goal
float32[] achieved_path    # phi after each sub-step of the last step, goal after goal (empty after a reset)
