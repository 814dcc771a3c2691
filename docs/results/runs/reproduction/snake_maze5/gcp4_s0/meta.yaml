git: 7747c0a
build:
  type: Release
  flags: " -O3 -DNDEBUG -march=native -Wall -Wextra -Werror -Wno-deprecated-copy -Wno-class-memaccess -Wno-maybe-uninitialized"
cpu: AMD EPYC
threads: 1
sessions:
  - command: /work/main/runs/reproduction/.bin/gcp_train --env snake_maze5 --agent gcp4 --seed 0 --steps 150000 --threads 1 --out runs/reproduction/snake_maze5/gcp4_s0 --force
    start: 2026-12-25T11:28:12Z
    end: 2026-12-25T12:23:56Z
