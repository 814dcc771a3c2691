git: 1900606
build:
  type: Release
  flags: " -O3 -DNDEBUG -march=native -Wall -Wextra -Werror -Wno-deprecated-copy -Wno-class-memaccess -Wno-maybe-uninitialized"
cpu: AMD EPYC
threads: 1
sessions:
  - command: /work/main/runs/reproduction/.bin/gcp_train --env gc_cartpole --agent sac_her_seq --seed 3 --steps 200000 --threads 1 --out runs/reproduction/gc_cartpole/sac_her_seq_s3 --force
    start: 2026-12-22T13:55:26Z
    end: 2026-12-22T14:09:14Z
