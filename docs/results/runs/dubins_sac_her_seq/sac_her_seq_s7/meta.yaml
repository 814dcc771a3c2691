git: 184b3f9-dirty
build:
  type: Release
  flags: " -O3 -DNDEBUG -march=native -Wall -Wextra -Werror -Wno-deprecated-copy -Wno-class-memaccess -Wno-maybe-uninitialized"
cpu: AMD EPYC
threads: 1
sessions:
  - command: runs/dubins_sac_her_seq/.bin/gcp_train --env dubins_hallway --agent sac_her_seq --seed 7 --steps 100000 --threads 1 --out runs/dubins_sac_her_seq/sac_her_seq_s7 --force
    start: 2026-12-20T12:29:03Z
    end: 2026-12-20T12:42:44Z
