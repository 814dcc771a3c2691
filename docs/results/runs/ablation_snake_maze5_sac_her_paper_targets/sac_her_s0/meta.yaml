git: 161421b
build:
  type: Release
  flags: " -O3 -DNDEBUG -march=native -Wall -Wextra -Werror -Wno-deprecated-copy -Wno-class-memaccess -Wno-maybe-uninitialized"
cpu: AMD EPYC
threads: 1
sessions:
  - command: runs/ablation_snake_maze5_sac_her_paper_targets/.bin/gcp_train --env snake_maze5 --agent sac_her --seed 0 --steps 150000 --threads 1 --out runs/ablation_snake_maze5_sac_her_paper_targets/sac_her_s0 --force --config src/config/ablations/paper_targets.yaml
    start: 2026-12-22T12:04:51Z
    end: 2026-12-22T12:45:59Z
