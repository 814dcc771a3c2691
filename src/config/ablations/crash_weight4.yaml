# Each stored crash (the car's step onto a wall, stored once under absorbing_once) sampled four times as often as
# any other stored step: a fixed priority on the transitions that tell the critic where the walls are (in the
# spirit of prioritized replay, Schaul et al. 2016, without TD-error priorities or importance weights).
# Issue 10's probe (docs/results/issue10_probes.md, section 13) found the critic valuing actions that crash at
# 1.3 to 1.5 beside a wall, where the truth is 0; scripts/probe_crashes counts crashes at 3 to 5 percent of the
# stored steps. Ours, not in the paper. Not adopted: on seeds 0 to 7 it mends seed 5 and loses seeds 6 and 7 (section 14).
absorbing_weight: 4
