# Training starts drawn again while the plan's first goal lies more than 120 degrees from the car's heading: a car
# that cannot turn round in a corridor cannot reach such a goal. Issue 10's crash count (scripts/probe_crashes,
# docs/results/issue10_probes.md, section 14) found a third of Dubins' random training episodes (762 of 2432 from
# 20k on, seed 5) starting so, and 757 of them crashing: 65% of the crashes, data from tasks that cannot be done.
# Ours: the paper samples starts and goals uniformly in the maze (and does not say how the car faces). Dubins'
# default since issue 10 (its ten seeds: docs/results/dubins_hallway.md); this file made the pilot.
redraw_behind_starts: true
