git: f75d904
build:
  type: Release
  flags: " -O3 -DNDEBUG -march=native -Wall -Wextra -Werror -Wno-deprecated-copy -Wno-class-memaccess -Wno-maybe-uninitialized"
cpu: AMD EPYC
threads: 1
sessions:
  - command: /work/main/runs/reproduction/.bin/gcp_train --env gc_cartpole --agent sac_her --seed 6 --steps 200000 --threads 1 --out runs/reproduction/gc_cartpole/sac_her_s6 --force
    start: 2026-12-25T04:21:25Z
    end: 2026-12-25T04:38:32Z
