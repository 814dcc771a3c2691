# Two gradient updates per environment step (update-to-data ratio 2; the paper's appendix A.6 tries it on
# GC-Humanoid-Walk) instead of one: the critic gets twice the fitting per sample, for issue 10's Dubins critic that
# barely separates crashing starts from those that get into a branch (scripts/probe_junction). Not the paper's
# Dubins setting.
updates_per_step: 2
