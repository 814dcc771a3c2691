git: 7ab1423
build:
  type: Release
  flags: " -O3 -DNDEBUG -march=native -Wall -Wextra -Werror -Wno-deprecated-copy -Wno-class-memaccess -Wno-maybe-uninitialized"
cpu: AMD EPYC
threads: 1
sessions:
  - command: /work/main/runs/reproduction/.bin/gcp_train --env dubins_hallway --agent gcp4 --seed 2 --steps 200000 --threads 1 --out runs/reproduction/dubins_hallway/gcp4_s2 --force
    start: 2026-12-21T23:33:00Z
    end: 2026-12-22T00:01:23Z
