git: 011b8b6
build:
  type: Release
  flags: " -O3 -DNDEBUG -march=native -Wall -Wextra -Werror -Wno-deprecated-copy -Wno-class-memaccess -Wno-maybe-uninitialized"
cpu: AMD EPYC
threads: 1
sessions:
  - command: /work/main/runs/reproduction/.bin/gcp_train --env dubins_hallway --agent gcp2_no_fg_her --seed 2 --steps 200000 --threads 1 --out runs/reproduction/dubins_hallway/gcp2_no_fg_her_s2 --force
    start: 2026-12-22T02:45:49Z
    end: 2026-12-22T02:49:03Z
    stopped: signal 15 at step 39446
  - command: /work/main/runs/reproduction/.bin/gcp_train --resume runs/reproduction/dubins_hallway/gcp2_no_fg_her_s2
    start: 2026-12-22T02:49:33Z
    end: 2026-12-22T03:02:43Z
