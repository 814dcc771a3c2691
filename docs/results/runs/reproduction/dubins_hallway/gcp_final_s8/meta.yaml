git: 97210bd
build:
  type: Release
  flags: " -O3 -DNDEBUG -march=native -Wall -Wextra -Werror -Wno-deprecated-copy -Wno-class-memaccess -Wno-maybe-uninitialized"
cpu: AMD EPYC
threads: 1
sessions:
  - command: /work/main/runs/reproduction/.bin/gcp_train --env dubins_hallway --agent gcp_final --seed 8 --steps 200000 --threads 1 --out runs/reproduction/dubins_hallway/gcp_final_s8 --force
    start: 2026-12-22T07:55:18Z
    end: ""
  - command: /work/main/runs/reproduction/.bin/gcp_train --resume runs/reproduction/dubins_hallway/gcp_final_s8
    start: 2026-12-22T08:22:45Z
    end: 2026-12-22T08:36:41Z
