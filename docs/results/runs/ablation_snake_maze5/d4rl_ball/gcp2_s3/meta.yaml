git: 5dfd05c
build:
  type: Release
  flags: " -O3 -DNDEBUG -march=native -Wall -Wextra -Werror -Wno-deprecated-copy -Wno-class-memaccess -Wno-maybe-uninitialized"
cpu: AMD EPYC
threads: 1
sessions:
  - command: runs/ablation_snake_maze5/d4rl_ball/.bin/gcp_train --env snake_maze5 --agent gcp2 --seed 3 --steps 60000 --threads 1 --out runs/ablation_snake_maze5/d4rl_ball/gcp2_s3 --force --config src/config/ablations/d4rl_ball.yaml
    start: 2026-12-20T04:55:32Z
    end: 2026-12-20T06:06:43Z
