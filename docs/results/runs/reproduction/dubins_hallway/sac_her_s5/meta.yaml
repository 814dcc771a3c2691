git: fd952ce
build:
  type: Release
  flags: " -O3 -DNDEBUG -march=native -Wall -Wextra -Werror -Wno-deprecated-copy -Wno-class-memaccess -Wno-maybe-uninitialized"
cpu: AMD EPYC
threads: 1
sessions:
  - command: /work/main/runs/reproduction/.bin/gcp_train --env dubins_hallway --agent sac_her --seed 5 --steps 200000 --threads 1 --out runs/reproduction/dubins_hallway/sac_her_s5 --force
    start: 2026-12-22T08:36:42Z
    end: 2026-12-22T08:38:09Z
    stopped: signal 15 at step 25500
  - command: /work/main/runs/reproduction/.bin/gcp_train --resume runs/reproduction/dubins_hallway/sac_her_s5
    start: 2026-12-22T08:38:38Z
    end: 2026-12-22T09:08:07Z
