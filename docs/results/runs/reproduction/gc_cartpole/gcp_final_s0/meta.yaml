git: a904eeb
build:
  type: Release
  flags: " -O3 -DNDEBUG -march=native -Wall -Wextra -Werror -Wno-deprecated-copy -Wno-class-memaccess -Wno-maybe-uninitialized"
cpu: AMD EPYC
threads: 1
sessions:
  - command: /work/main/runs/reproduction/.bin/gcp_train --env gc_cartpole --agent gcp_final --seed 0 --steps 200000 --threads 1 --out runs/reproduction/gc_cartpole/gcp_final_s0 --force
    start: 2026-12-22T14:09:15Z
    end: ""
  - command: /work/main/runs/reproduction/.bin/gcp_train --resume runs/reproduction/gc_cartpole/gcp_final_s0
    start: 2026-12-22T14:37:29Z
    end: 2026-12-22T14:38:05Z
    stopped: signal 15 at step 53814
  - command: /work/main/runs/reproduction/.bin/gcp_train --resume runs/reproduction/gc_cartpole/gcp_final_s0
    start: 2026-12-22T15:24:42Z
    end: 2026-12-22T15:26:16Z
    stopped: signal 15 at step 72843
  - command: /work/main/runs/reproduction/.bin/gcp_train --resume runs/reproduction/gc_cartpole/gcp_final_s0
    start: 2026-12-22T15:38:31Z
    end: 2026-12-22T15:47:58Z
