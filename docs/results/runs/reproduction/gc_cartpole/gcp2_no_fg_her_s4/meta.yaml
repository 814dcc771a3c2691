git: d75088e
build:
  type: Release
  flags: " -O3 -DNDEBUG -march=native -Wall -Wextra -Werror -Wno-deprecated-copy -Wno-class-memaccess -Wno-maybe-uninitialized"
cpu: AMD EPYC
threads: 1
sessions:
  - command: /work/main/runs/reproduction/.bin/gcp_train --env gc_cartpole --agent gcp2_no_fg_her --seed 4 --steps 200000 --threads 1 --out runs/reproduction/gc_cartpole/gcp2_no_fg_her_s4 --force
    start: 2026-12-24T22:48:01Z
    end: 2026-12-24T22:48:59Z
    stopped: signal 15 at step 17152
  - command: /work/main/runs/reproduction/.bin/gcp_train --resume runs/reproduction/gc_cartpole/gcp2_no_fg_her_s4
    start: 2026-12-24T22:49:36Z
    end: 2026-12-24T22:51:44Z
    stopped: signal 15 at step 35931
  - command: /work/main/runs/reproduction/.bin/gcp_train --resume runs/reproduction/gc_cartpole/gcp2_no_fg_her_s4
    start: 2026-12-24T23:27:15Z
    end: 2026-12-24T23:44:51Z
