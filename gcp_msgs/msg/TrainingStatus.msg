# The agent's training status, published at 1 Hz on `status`.
Header header
uint64 steps
float32 steps_per_second
float32 success_rate       # latest evaluation; NaN before the first
float32 critic_loss
float32 actor_loss
float32 temperature        # SAC's temperature after the latest update (execution: the checkpoint's)
uint64 goal_switches       # goal_switch messages published so far
bool done                  # true in the last status of a run (training or execution finished)
