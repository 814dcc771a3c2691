git: 429207f-dirty
build:
  type: Release
  flags: " -O3 -DNDEBUG -march=native -Wall -Wextra -Werror -Wno-deprecated-copy -Wno-class-memaccess -Wno-maybe-uninitialized"
cpu: AMD EPYC
threads: 1
sessions:
  - command: /work/main/runs/reproduction/.bin/gcp_train --env gc_cartpole --agent gcp_final --seed 3 --steps 200000 --threads 1 --out runs/reproduction/gc_cartpole/gcp_final_s3 --force
    start: 2026-12-22T15:48:41Z
    end: 2026-12-22T15:51:18Z
    stopped: signal 15 at step 40728
  - command: /work/main/runs/reproduction/.bin/gcp_train --resume runs/reproduction/gc_cartpole/gcp_final_s3
    start: 2026-12-22T16:03:49Z
    end: 2026-12-22T16:15:33Z
