# A grid small enough to try the sweep in a minute (scripts/sweep src/config/sweeps/smoke.yaml; scripts/test_sweep
# runs it locally and through a single-node Slurm): two agents x two seeds of 2000 Dubins Hallway steps.
runs: runs/sweep_smoke
archive: none
cells:
  - env: dubins_hallway
    agents: [gcp2, sac_her_seq]
    seeds: 0-1
    steps: 2000
    flags: [--random-steps, 500, --eval-every, 1000, --eval-episodes, 1]
