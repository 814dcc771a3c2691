git: 1a084c0
build:
  type: Release
  flags: " -O3 -DNDEBUG -march=native -Wall -Wextra -Werror -Wno-deprecated-copy -Wno-class-memaccess -Wno-maybe-uninitialized"
cpu: AMD EPYC
threads: 1
sessions:
  - command: runs/ablation_dubins_hallway/crash_weight4/.bin/gcp_train --env dubins_hallway --agent gcp2 --seed 6 --steps 100000 --threads 1 --out runs/ablation_dubins_hallway/crash_weight4/gcp2_s6 --force --config src/config/ablations/crash_weight4.yaml
    start: 2026-12-20T08:04:04Z
    end: 2026-12-20T08:21:22Z
