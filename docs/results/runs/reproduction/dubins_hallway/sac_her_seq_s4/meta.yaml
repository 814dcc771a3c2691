git: 02f2366-dirty
build:
  type: Release
  flags: " -O3 -DNDEBUG -march=native -Wall -Wextra -Werror -Wno-deprecated-copy -Wno-class-memaccess -Wno-maybe-uninitialized"
cpu: AMD EPYC
threads: 1
sessions:
  - command: /work/main/runs/reproduction/.bin/gcp_train --env dubins_hallway --agent sac_her_seq --seed 4 --steps 200000 --threads 1 --out runs/reproduction/dubins_hallway/sac_her_seq_s4 --force
    start: 2026-12-21T18:13:14Z
    end: ""
  - command: /work/main/runs/reproduction/.bin/gcp_train --resume runs/reproduction/dubins_hallway/sac_her_seq_s4
    start: 2026-12-21T18:18:11Z
    end: 2026-12-21T18:50:58Z
