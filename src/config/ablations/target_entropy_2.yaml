# SAC's temperature aims at an entropy of -2 dim(A) instead of -dim(A) (Haarnoja et al. 2018): the policy's noise
# is held lower. Issue 10: under the paper's stochastic evaluation, Dubins Hallway's dips are junction turns whose
# margin is narrow (docs/results/issue10_probes.md, section 11), and the policy's own noise turns a narrow success
# into a share of crashes. Not the paper's setting.
sac:
  target_entropy_per_dim: -2.0
