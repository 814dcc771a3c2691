git: 0e1e991
build:
  type: Release
  flags: " -O3 -DNDEBUG -march=native -Wall -Wextra -Werror -Wno-deprecated-copy -Wno-class-memaccess -Wno-maybe-uninitialized"
cpu: AMD EPYC
threads: 1
sessions:
  - command: runs/ablation_snake_maze5/n_step5_clip_all/.bin/gcp_train --env snake_maze5 --agent gcp2 --seed 3 --steps 60000 --threads 1 --out runs/ablation_snake_maze5/n_step5_clip_all/gcp2_s3 --force --config src/config/ablations/n_step5_clip_all.yaml
    start: 2026-12-15T21:42:01Z
    end: 2026-12-15T22:05:49Z
