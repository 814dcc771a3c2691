git: b6c5c39
build:
  type: Release
  flags: " -O3 -DNDEBUG -march=native -Wall -Wextra -Werror -Wno-deprecated-copy -Wno-class-memaccess -Wno-maybe-uninitialized"
cpu: AMD EPYC
threads: 1
sessions:
  - command: /work/main/runs/reproduction/.bin/gcp_train --env snake_maze5 --agent sac_her --seed 4 --steps 150000 --threads 1 --out runs/reproduction/snake_maze5/sac_her_s4 --force
    start: 2026-12-25T07:28:31Z
    end: 2026-12-25T07:31:52Z
    stopped: signal 15 at step 12470
  - command: /work/main/runs/reproduction/.bin/gcp_train --resume runs/reproduction/snake_maze5/sac_her_s4
    start: 2026-12-25T07:49:36Z
    end: ""
  - command: /work/main/runs/reproduction/.bin/gcp_train --resume runs/reproduction/snake_maze5/sac_her_s4
    start: 2026-12-25T08:06:14Z
    end: 2026-12-25T08:54:40Z
