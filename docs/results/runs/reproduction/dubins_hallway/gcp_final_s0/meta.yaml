git: b8ad25b
build:
  type: Release
  flags: " -O3 -DNDEBUG -march=native -Wall -Wextra -Werror -Wno-deprecated-copy -Wno-class-memaccess -Wno-maybe-uninitialized"
cpu: AMD EPYC
threads: 1
sessions:
  - command: /work/main/runs/reproduction/.bin/gcp_train --env dubins_hallway --agent gcp_final --seed 0 --steps 200000 --threads 1 --out runs/reproduction/dubins_hallway/gcp_final_s0 --force
    start: 2026-12-21T18:50:40Z
    end: ""
  - command: /work/main/runs/reproduction/.bin/gcp_train --resume runs/reproduction/dubins_hallway/gcp_final_s0
    start: 2026-12-21T18:57:30Z
    end: 2026-12-21T18:59:27Z
    stopped: signal 15 at step 72560
  - command: /work/main/runs/reproduction/.bin/gcp_train --resume runs/reproduction/dubins_hallway/gcp_final_s0
    start: 2026-12-21T18:59:45Z
    end: 2026-12-21T19:10:50Z
