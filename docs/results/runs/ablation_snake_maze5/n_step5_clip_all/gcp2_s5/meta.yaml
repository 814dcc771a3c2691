git: bec9f6a
build:
  type: Release
  flags: " -O3 -DNDEBUG -march=native -Wall -Wextra -Werror -Wno-deprecated-copy -Wno-class-memaccess -Wno-maybe-uninitialized"
cpu: AMD EPYC
threads: 1
sessions:
  - command: runs/ablation_snake_maze5/n_step5_clip_all/.bin/gcp_train --env snake_maze5 --agent gcp2 --seed 5 --steps 60000 --threads 1 --out runs/ablation_snake_maze5/n_step5_clip_all/gcp2_s5 --force
    start: 2026-12-20T00:27:59Z
    end: 2026-12-20T01:14:08Z
