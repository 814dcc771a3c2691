git: 1900606
build:
  type: Release
  flags: " -O3 -DNDEBUG -march=native -Wall -Wextra -Werror -Wno-deprecated-copy -Wno-class-memaccess -Wno-maybe-uninitialized"
cpu: AMD EPYC
threads: 1
sessions:
  - command: /work/main/runs/reproduction/.bin/gcp_train --env gc_cartpole --agent gcp2 --seed 0 --steps 200000 --threads 1 --out runs/reproduction/gc_cartpole/gcp2_s0 --force
    start: 2026-12-22T12:03:05Z
    end: 2026-12-22T12:04:37Z
    stopped: signal 15 at step 25525
  - command: /work/main/runs/reproduction/.bin/gcp_train --resume runs/reproduction/gc_cartpole/gcp2_s0
    start: 2026-12-22T12:47:26Z
    end: 2026-12-22T13:00:11Z
