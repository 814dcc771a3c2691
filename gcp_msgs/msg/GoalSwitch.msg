# A change of the behavioural goal bg (eq. 3 / 5 of the paper): published by the agent on `goal_switch`.
Header header
uint32 episode
uint32 step                # the step whose state reached the previous bg
float32[] previous_bg
float32[] new_bg
float32[] fg               # the conditioning final goal after the switch
uint32 plan_left           # goals left in the new plan
string reason              # "reached": the previous bg was reached
