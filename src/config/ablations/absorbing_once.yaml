# A stuck Dubins car is an absorbing state: its TD target ends there (absorbing_terminal) and its step is stored
# once, not the thirty-odd times its episode repeats it (absorbing_once; the environment's episode is unchanged).
# Issue 10's junction probe (scripts/probe_junction): with the paper's bootstrapped targets the critic values
# crashing starts at about 0.6 (their value is 0) and the stuck car at 0.74 to 0.90 on all ten seeds, a TD error of
# only (1 - gamma) of the value pulling it down; with absorbing_terminal alone, starts that get into the branch 20
# times in 20 are valued 0.10 to 0.36 (their value is about 0.85): each crash's repeats flood the replay near the
# walls with zeros (and, relabelled, with goals at the crash point). Ours, not in the paper.
absorbing_terminal: true
absorbing_once: true
