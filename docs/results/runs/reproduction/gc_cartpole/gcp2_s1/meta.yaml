git: 1900606
build:
  type: Release
  flags: " -O3 -DNDEBUG -march=native -Wall -Wextra -Werror -Wno-deprecated-copy -Wno-class-memaccess -Wno-maybe-uninitialized"
cpu: AMD EPYC
threads: 1
sessions:
  - command: /work/main/runs/reproduction/.bin/gcp_train --env gc_cartpole --agent gcp2 --seed 1 --steps 200000 --threads 1 --out runs/reproduction/gc_cartpole/gcp2_s1 --force
    start: 2026-12-22T12:04:06Z
    end: 2026-12-22T12:04:36Z
    stopped: signal 15 at step 11644
  - command: /work/main/runs/reproduction/.bin/gcp_train --resume runs/reproduction/gc_cartpole/gcp2_s1
    start: 2026-12-22T12:47:25Z
    end: 2026-12-22T13:01:05Z
