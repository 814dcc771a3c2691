# The TD target stops at a stuck Dubins car (absorbing_terminal.yaml) and the critic gets two updates per
# environment step (utd2.yaml). Issue 10's probes: with the paper's bootstrapped targets a stuck car's TD error is
# only (1 - gamma) of its value, so the critic keeps crashing junction starts at about 0.6 (scripts/probe_junction),
# and two updates per step do not change that (seeds 1 and 2); with the absorbing target alone the same probe finds
# starts that get into the branch 20 times in 20 valued 0.10 to 0.36, where their value is about 0.85: the critic
# smears the crashes' zeros onto their neighbours. This asks whether more fitting sharpens that edge.
absorbing_terminal: true
updates_per_step: 2
absorbing_once: false  # every stuck repeat stored (the default before absorbing_once)
