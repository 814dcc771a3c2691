# The paper's Tables 1-4 on Dubins Hallway, SnakeMaze5 and GC-Cartpole (issue 15): every agent of the tables, each
# environment's budget long enough for the slowest agent the paper reports (Dubins: GCP-final reaches 99% at 124.7k
# +- 25.0k; SnakeMaze5: GCP-final w/o bg at 89.5k +- 25.2k; Cartpole: SAC+HER at 100.3k +- 30.6k), ten seeds for
# GCP-2, GCP-final, SAC+HER and SAC+HER+SEQ on Dubins and Cartpole, five for every other cell.
#   scripts/sweep src/config/sweeps/reproduction.yaml                     # this machine, resumable
#   scripts/sweep src/config/sweeps/reproduction.yaml --backend slurm     # a Slurm cluster (shared file system)
# SAC+HER's discount is the environment's sac_her_gamma (0.995 on SnakeMaze5 and Cartpole, paper A.3).
# GC-Humanoid-Walk gets this machine's budget (the last cell); its paper-size grid is humanoid_paper.yaml.
runs: runs/reproduction
# The cells run in this order, each agent's seeds in turn: every agent of an environment gets its first five seeds
# before the four agents that get ten have their other five, so a sweep stopped part-way leaves whole tables. One
# exception: two SnakeMaze5 seeds of GCP-2 and SAC+HER come straight after Dubins, so that every claim of the paper
# has a first measurement (SAC+HER failing on long horizons is SnakeMaze5's alone) before Cartpole's 70 runs.
cells:
  - env: dubins_hallway
    agents: [gcp2, sac_her_seq, gcp_final, sac_her, gcp3, gcp4, gcp2_no_bg_her, gcp2_no_fg_her, gcp_final_no_bg_her,
             gcp_final_no_fg_her]
    seeds: 0-4
    steps: 200000
  - env: dubins_hallway
    agents: [gcp2, sac_her_seq, gcp_final, sac_her]
    seeds: 5-9
    steps: 200000
  - env: snake_maze5
    agents: [gcp2, sac_her]
    seeds: 0-1
    steps: 150000
  - env: gc_cartpole
    agents: [gcp2, sac_her_seq, gcp_final, sac_her, gcp3, gcp4, gcp2_no_bg_her, gcp2_no_fg_her, gcp_final_no_bg_her,
             gcp_final_no_fg_her]
    seeds: 0-4
    steps: 200000
  - env: gc_cartpole
    agents: [gcp2, sac_her_seq, gcp_final, sac_her]
    seeds: 5-9
    steps: 200000
  - env: snake_maze5
    agents: [gcp2, sac_her]
    seeds: 2-4
    steps: 150000
  - env: snake_maze5
    agents: [gcp3, gcp4, gcp_final, sac_her_seq, gcp2_no_bg_her, gcp2_no_fg_her, gcp_final_no_bg_her,
             gcp_final_no_fg_her]
    seeds: 0-4
    steps: 150000
  # GC-Humanoid-Walk at this machine's budget: the paper's 20M steps are about a week per run here (humanoid_paper.yaml
  # is that grid, for a cluster). 300k steps (250k of them learning, about 4-5 hours a run beside another) for the
  # two agents of the Humanoid claim (Table 2), three seeds; each evaluation case run 10 times, as in the paper.
  - env: gc_humanoid_walk
    agents: [gcp2, sac_her_seq]
    seeds: 0-2
    steps: 300000
    flags: [--eval-episodes, "10", --eval-every, "25000"]
