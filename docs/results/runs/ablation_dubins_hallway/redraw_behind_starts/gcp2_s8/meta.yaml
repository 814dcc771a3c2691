git: 184b3f9
build:
  type: Release
  flags: " -O3 -DNDEBUG -march=native -Wall -Wextra -Werror -Wno-deprecated-copy -Wno-class-memaccess -Wno-maybe-uninitialized"
cpu: AMD EPYC
threads: 1
sessions:
  - command: runs/ablation_dubins_hallway/redraw_behind_starts/.bin/gcp_train --env dubins_hallway --agent gcp2 --seed 8 --steps 100000 --threads 1 --out runs/ablation_dubins_hallway/redraw_behind_starts/gcp2_s8 --force --config src/config/ablations/redraw_behind_starts.yaml
    start: 2026-12-20T11:46:54Z
    end: 2026-12-20T11:56:52Z
