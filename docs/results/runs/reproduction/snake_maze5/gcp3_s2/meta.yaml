git: 7747c0a
build:
  type: Release
  flags: " -O3 -DNDEBUG -march=native -Wall -Wextra -Werror -Wno-deprecated-copy -Wno-class-memaccess -Wno-maybe-uninitialized"
cpu: AMD EPYC
threads: 1
sessions:
  - command: /work/main/runs/reproduction/.bin/gcp_train --env snake_maze5 --agent gcp3 --seed 2 --steps 150000 --threads 1 --out runs/reproduction/snake_maze5/gcp3_s2 --force
    start: 2026-12-25T09:50:51Z
    end: 2026-12-25T09:53:14Z
    stopped: signal 15 at step 12781
  - command: /work/main/runs/reproduction/.bin/gcp_train --resume runs/reproduction/snake_maze5/gcp3_s2
    start: 2026-12-25T10:06:44Z
    end: 2026-12-25T10:18:28Z
    stopped: signal 15 at step 45639
  - command: /work/main/runs/reproduction/.bin/gcp_train --resume runs/reproduction/snake_maze5/gcp3_s2
    start: 2026-12-25T10:33:55Z
    end: ""
  - command: /work/main/runs/reproduction/.bin/gcp_train --resume runs/reproduction/snake_maze5/gcp3_s2
    start: 2026-12-25T10:48:25Z
    end: 2026-12-25T11:26:20Z
