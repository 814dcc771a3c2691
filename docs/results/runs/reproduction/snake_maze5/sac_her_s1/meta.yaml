git: 161421b
build:
  type: Release
  flags: " -O3 -DNDEBUG -march=native -Wall -Wextra -Werror -Wno-deprecated-copy -Wno-class-memaccess -Wno-maybe-uninitialized"
cpu: AMD EPYC
threads: 1
sessions:
  - command: /work/main/runs/reproduction/.bin/gcp_train --env snake_maze5 --agent sac_her --seed 1 --steps 150000 --threads 1 --out runs/reproduction/snake_maze5/sac_her_s1 --force
    start: 2026-12-22T10:56:03Z
    end: ""
  - command: /work/main/runs/reproduction/.bin/gcp_train --resume runs/reproduction/snake_maze5/sac_her_s1
    start: 2026-12-22T11:25:50Z
    end: 2026-12-22T11:28:53Z
    stopped: signal 15 at step 29941
  - command: /work/main/runs/reproduction/.bin/gcp_train --resume runs/reproduction/snake_maze5/sac_her_s1
    start: 2026-12-22T11:29:28Z
    end: 2026-12-22T12:04:05Z
