git: 184b3f9
build:
  type: Release
  flags: " -O3 -DNDEBUG -march=native -Wall -Wextra -Werror -Wno-deprecated-copy -Wno-class-memaccess -Wno-maybe-uninitialized"
cpu: AMD EPYC
threads: 1
sessions:
  - command: runs/ablation_dubins_hallway/redraw_behind_starts/.bin/gcp_train --env dubins_hallway --agent gcp2 --seed 3 --steps 100000 --threads 1 --out runs/ablation_dubins_hallway/redraw_behind_starts/gcp2_s3 --force --config src/config/ablations/redraw_behind_starts.yaml
    start: 2026-12-20T11:29:56Z
    end: 2026-12-20T11:38:42Z
