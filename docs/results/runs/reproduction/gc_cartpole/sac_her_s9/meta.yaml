git: 0074a1e
build:
  type: Release
  flags: " -O3 -DNDEBUG -march=native -Wall -Wextra -Werror -Wno-deprecated-copy -Wno-class-memaccess -Wno-maybe-uninitialized"
cpu: AMD EPYC
threads: 1
sessions:
  - command: /work/main/runs/reproduction/.bin/gcp_train --env gc_cartpole --agent sac_her --seed 9 --steps 200000 --threads 1 --out runs/reproduction/gc_cartpole/sac_her_s9 --force
    start: 2026-12-25T04:38:32Z
    end: 2026-12-25T04:39:59Z
    stopped: signal 15 at step 18697
  - command: /work/main/runs/reproduction/.bin/gcp_train --resume runs/reproduction/gc_cartpole/sac_her_s9
    start: 2026-12-25T05:14:14Z
    end: 2026-12-25T05:32:33Z
