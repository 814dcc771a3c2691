# SAC's temperature aims at an entropy of -dim(A) / 2 (jaxrl's default, which the xpag library wraps) instead
# of -dim(A) (Haarnoja et al. 2018).
sac:
  target_entropy_per_dim: -0.5
