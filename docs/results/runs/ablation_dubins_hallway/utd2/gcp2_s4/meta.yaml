git: 7a81dda
build:
  type: Release
  flags: " -O3 -DNDEBUG -march=native -Wall -Wextra -Werror -Wno-deprecated-copy -Wno-class-memaccess -Wno-maybe-uninitialized"
cpu: AMD EPYC
threads: 1
sessions:
  - command: runs/ablation_dubins_hallway/utd2/.bin/gcp_train --env dubins_hallway --agent gcp2 --seed 4 --steps 100000 --threads 1 --out runs/ablation_dubins_hallway/utd2/gcp2_s4 --force --config src/config/ablations/utd2.yaml
    start: 2026-12-20T04:24:08Z
    end: 2026-12-20T05:21:04Z
