git: b6c5c39
build:
  type: Release
  flags: " -O3 -DNDEBUG -march=native -Wall -Wextra -Werror -Wno-deprecated-copy -Wno-class-memaccess -Wno-maybe-uninitialized"
cpu: AMD EPYC
threads: 1
sessions:
  - command: /work/main/runs/reproduction/.bin/gcp_train --env snake_maze5 --agent gcp3 --seed 1 --steps 150000 --threads 1 --out runs/reproduction/snake_maze5/gcp3_s1 --force
    start: 2026-12-25T08:54:41Z
    end: 2026-12-25T09:52:51Z
