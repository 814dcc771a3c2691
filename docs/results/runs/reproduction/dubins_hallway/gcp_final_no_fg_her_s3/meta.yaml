git: 011b8b6
build:
  type: Release
  flags: " -O3 -DNDEBUG -march=native -Wall -Wextra -Werror -Wno-deprecated-copy -Wno-class-memaccess -Wno-maybe-uninitialized"
cpu: AMD EPYC
threads: 1
sessions:
  - command: /work/main/runs/reproduction/.bin/gcp_train --env dubins_hallway --agent gcp_final_no_fg_her --seed 3 --steps 200000 --threads 1 --out runs/reproduction/dubins_hallway/gcp_final_no_fg_her_s3 --force
    start: 2026-12-22T04:29:28Z
    end: 2026-12-22T04:45:29Z
