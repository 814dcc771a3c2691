git: 94af823
build:
  type: Release
  flags: " -O3 -DNDEBUG -march=native -Wall -Wextra -Werror -Wno-deprecated-copy -Wno-class-memaccess -Wno-maybe-uninitialized"
cpu: AMD EPYC
threads: 1
sessions:
  - command: /work/main/runs/reproduction/.bin/gcp_train --env dubins_hallway --agent gcp2 --seed 9 --steps 200000 --threads 1 --out runs/reproduction/dubins_hallway/gcp2_s9 --force
    start: 2026-12-22T05:56:10Z
    end: 2026-12-22T06:19:21Z
