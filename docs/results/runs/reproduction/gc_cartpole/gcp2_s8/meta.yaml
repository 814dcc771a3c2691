git: f75d904
build:
  type: Release
  flags: " -O3 -DNDEBUG -march=native -Wall -Wextra -Werror -Wno-deprecated-copy -Wno-class-memaccess -Wno-maybe-uninitialized"
cpu: AMD EPYC
threads: 1
sessions:
  - command: /work/main/runs/reproduction/.bin/gcp_train --env gc_cartpole --agent gcp2 --seed 8 --steps 200000 --threads 1 --out runs/reproduction/gc_cartpole/gcp2_s8 --force
    start: 2026-12-25T01:45:13Z
    end: ""
  - command: /work/main/runs/reproduction/.bin/gcp_train --resume runs/reproduction/gc_cartpole/gcp2_s8
    start: 2026-12-25T02:03:27Z
    end: 2026-12-25T02:17:20Z
