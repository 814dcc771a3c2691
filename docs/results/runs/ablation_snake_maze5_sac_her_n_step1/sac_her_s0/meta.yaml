git: 2692933
build:
  type: Release
  flags: " -O3 -DNDEBUG -march=native -Wall -Wextra -Werror -Wno-deprecated-copy -Wno-class-memaccess -Wno-maybe-uninitialized"
cpu: AMD EPYC
threads: 1
sessions:
  - command: runs/ablation_snake_maze5_sac_her_n_step1/.bin/gcp_train --env snake_maze5 --agent sac_her --seed 0 --steps 150000 --threads 1 --out runs/ablation_snake_maze5_sac_her_n_step1/sac_her_s0 --force --config src/config/ablations/n_step1.yaml
    start: 2026-12-22T14:38:22Z
    end: 2026-12-22T15:21:25Z
