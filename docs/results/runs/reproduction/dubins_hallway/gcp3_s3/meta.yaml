git: b8ad25b
build:
  type: Release
  flags: " -O3 -DNDEBUG -march=native -Wall -Wextra -Werror -Wno-deprecated-copy -Wno-class-memaccess -Wno-maybe-uninitialized"
cpu: AMD EPYC
threads: 1
sessions:
  - command: /work/main/runs/reproduction/.bin/gcp_train --env dubins_hallway --agent gcp3 --seed 3 --steps 200000 --threads 1 --out runs/reproduction/dubins_hallway/gcp3_s3 --force
    start: 2026-12-21T20:45:23Z
    end: 2026-12-21T21:00:32Z
