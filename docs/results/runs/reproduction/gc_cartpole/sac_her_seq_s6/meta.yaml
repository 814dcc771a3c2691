git: f75d904
build:
  type: Release
  flags: " -O3 -DNDEBUG -march=native -Wall -Wextra -Werror -Wno-deprecated-copy -Wno-class-memaccess -Wno-maybe-uninitialized"
cpu: AMD EPYC
threads: 1
sessions:
  - command: /work/main/runs/reproduction/.bin/gcp_train --env gc_cartpole --agent sac_her_seq --seed 6 --steps 200000 --threads 1 --out runs/reproduction/gc_cartpole/sac_her_seq_s6 --force
    start: 2026-12-25T02:34:43Z
    end: 2026-12-25T02:52:16Z
