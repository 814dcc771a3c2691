git: 429207f-dirty
build:
  type: Release
  flags: " -O3 -DNDEBUG -march=native -Wall -Wextra -Werror -Wno-deprecated-copy -Wno-class-memaccess -Wno-maybe-uninitialized"
cpu: AMD EPYC
threads: 1
sessions:
  - command: /work/main/runs/reproduction/.bin/gcp_train --env gc_cartpole --agent gcp_final --seed 2 --steps 200000 --threads 1 --out runs/reproduction/gc_cartpole/gcp_final_s2 --force
    start: 2026-12-22T15:47:59Z
    end: 2026-12-22T15:51:17Z
    stopped: signal 15 at step 49974
  - command: /work/main/runs/reproduction/.bin/gcp_train --resume runs/reproduction/gc_cartpole/gcp_final_s2
    start: 2026-12-22T16:03:49Z
    end: 2026-12-22T16:14:57Z
