git: 429207f-dirty
build:
  type: Release
  flags: " -O3 -DNDEBUG -march=native -Wall -Wextra -Werror -Wno-deprecated-copy -Wno-class-memaccess -Wno-maybe-uninitialized"
cpu: AMD EPYC
threads: 1
sessions:
  - command: /work/main/runs/reproduction/.bin/gcp_train --env gc_cartpole --agent gcp3 --seed 0 --steps 200000 --threads 1 --out runs/reproduction/gc_cartpole/gcp3_s0 --force
    start: 2026-12-22T16:57:21Z
    end: 2026-12-22T17:11:31Z
