git: fd952ce
build:
  type: Release
  flags: " -O3 -DNDEBUG -march=native -Wall -Wextra -Werror -Wno-deprecated-copy -Wno-class-memaccess -Wno-maybe-uninitialized"
cpu: AMD EPYC
threads: 1
sessions:
  - command: /work/main/runs/reproduction/.bin/gcp_train --env dubins_hallway --agent sac_her --seed 9 --steps 200000 --threads 1 --out runs/reproduction/dubins_hallway/sac_her_s9 --force
    start: 2026-12-22T09:31:08Z
    end: 2026-12-22T09:49:25Z
