# GC-Humanoid-Walk at the paper's size (Tables 1, 2 and 4: every agent, about 20M steps, the environment's
# train.steps), five seeds each. One run is about a week on 2 cores here (31.7 steps/s in docs/results/bench.md),
# so this grid is meant for a cluster:
#   scripts/sweep src/config/sweeps/humanoid_paper.yaml --backend slurm --no-wait
# and the same command without --no-wait later gathers the results. Each run resumes from its last snapshot, so a
# task stopped at the time limit continues when the grid is submitted again.
runs: runs/humanoid_paper
threads: 2
cells:
  - env: gc_humanoid_walk
    agents: [gcp2, gcp3, gcp4, gcp_final, sac_her, sac_her_seq, gcp2_no_bg_her, gcp2_no_fg_her, gcp_final_no_bg_her,
             gcp_final_no_fg_her]
    seeds: 0-4
    flags: [--eval-episodes, "10"]   # each evaluation case run 10 times, as in the paper (the env's default is 1)
slurm:
  time: "7-00:00:00"
  sbatch: [--mem=8G]
