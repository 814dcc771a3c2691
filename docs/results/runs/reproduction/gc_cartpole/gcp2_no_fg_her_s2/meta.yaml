git: c834e30
build:
  type: Release
  flags: " -O3 -DNDEBUG -march=native -Wall -Wextra -Werror -Wno-deprecated-copy -Wno-class-memaccess -Wno-maybe-uninitialized"
cpu: AMD EPYC
threads: 1
sessions:
  - command: /work/main/runs/reproduction/.bin/gcp_train --env gc_cartpole --agent gcp2_no_fg_her --seed 2 --steps 200000 --threads 1 --out runs/reproduction/gc_cartpole/gcp2_no_fg_her_s2 --force
    start: 2026-12-24T22:31:29Z
    end: 2026-12-24T22:47:55Z
