# Dubins Hallway's training starts as they were before redraw_behind_starts became its default (issue 10): drawn
# uniformly in the free space and kept even when the plan's first goal lies behind the car (the paper samples starts
# and goals uniformly in the maze and does not say how the car faces). docs/results/dubins_hallway_uniform_starts.md:
# ten seeds so.
redraw_behind_starts: false
