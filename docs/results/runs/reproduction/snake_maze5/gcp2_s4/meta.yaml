git: 0074a1e
build:
  type: Release
  flags: " -O3 -DNDEBUG -march=native -Wall -Wextra -Werror -Wno-deprecated-copy -Wno-class-memaccess -Wno-maybe-uninitialized"
cpu: AMD EPYC
threads: 1
sessions:
  - command: /work/main/runs/reproduction/.bin/gcp_train --env snake_maze5 --agent gcp2 --seed 4 --steps 150000 --threads 1 --out runs/reproduction/snake_maze5/gcp2_s4 --force
    start: 2026-12-25T06:29:32Z
    end: 2026-12-25T07:28:30Z
