# Actor and critics of two hidden layers of 512 (the paper's SnakeMaze5 size, Table 5) instead of Dubins' 256.
# Issue 10's junction probe (scripts/probe_junction) found the Dubins critic unable to separate starts that crash
# (value 0) from starts that get into a branch (about 0.85): 0.36 to 0.74 against 0.61 to 0.89 on the ten default
# seeds. A wider network resolves sharper value functions; not the paper's Dubins setting.
sac:
  hidden: [512, 512]
