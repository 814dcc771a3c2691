git: db672e0
build:
  type: Release
  flags: " -O3 -DNDEBUG -march=native -Wall -Wextra -Werror -Wno-deprecated-copy -Wno-class-memaccess -Wno-maybe-uninitialized"
cpu: AMD EPYC
threads: 1
sessions:
  - command: /work/main/runs/reproduction/.bin/gcp_train --env dubins_hallway --agent gcp4 --seed 4 --steps 200000 --threads 1 --out runs/reproduction/dubins_hallway/gcp4_s4 --force
    start: 2026-12-22T00:01:23Z
    end: 2026-12-22T00:05:04Z
    stopped: signal 15 at step 52406
  - command: /work/main/runs/reproduction/.bin/gcp_train --resume runs/reproduction/dubins_hallway/gcp4_s4
    start: 2026-12-22T00:39:09Z
    end: 2026-12-22T00:57:16Z
