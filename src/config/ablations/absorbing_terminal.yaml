# The TD target stops at absorbing states: a Dubins car that hit a wall stays stuck until its episode ends, so no
# reward can follow and its value is 0 under any policy. Bootstrapped (the paper's targets), the critic of issue 10's
# Dubins runs valued such a stuck state, 0.6 from the goal of case 0, at 0.83 to 0.88 on seeds 0 to 3 (gcp_probe),
# close to the 0.9 to 1.0 of the states that make the turn. The environment's episode is unchanged.
absorbing_terminal: true
absorbing_once: false  # every stuck repeat stored (the default before absorbing_once)
