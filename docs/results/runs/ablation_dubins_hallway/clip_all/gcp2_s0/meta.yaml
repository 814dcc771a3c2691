git: 0e1e991
build:
  type: Release
  flags: " -O3 -DNDEBUG -march=native -Wall -Wextra -Werror -Wno-deprecated-copy -Wno-class-memaccess -Wno-maybe-uninitialized"
cpu: AMD EPYC
threads: 1
sessions:
  - command: runs/ablation_dubins_hallway/clip_all/.bin/gcp_train --env dubins_hallway --agent gcp2 --seed 0 --steps 100000 --threads 1 --out runs/ablation_dubins_hallway/clip_all/gcp2_s0 --force --config src/config/ablations/clip_all.yaml
    start: 2026-12-15T21:30:23Z
    end: 2026-12-15T21:41:07Z
