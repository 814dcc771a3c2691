git: c834e30
build:
  type: Release
  flags: " -O3 -DNDEBUG -march=native -Wall -Wextra -Werror -Wno-deprecated-copy -Wno-class-memaccess -Wno-maybe-uninitialized"
cpu: AMD EPYC
threads: 1
sessions:
  - command: /work/main/runs/reproduction/.bin/gcp_train --env gc_cartpole --agent gcp4 --seed 3 --steps 200000 --threads 1 --out runs/reproduction/gc_cartpole/gcp4_s3 --force
    start: 2026-12-24T21:20:51Z
    end: 2026-12-24T21:39:16Z
