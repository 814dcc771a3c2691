git: ee0ee1a
build:
  type: Release
  flags: " -O3 -DNDEBUG -march=native -Wall -Wextra -Werror -Wno-deprecated-copy -Wno-class-memaccess -Wno-maybe-uninitialized"
cpu: AMD EPYC
threads: 1
sessions:
  - command: runs/ablation_dubins_sac_her_uniform_starts/.bin/gcp_train --env dubins_hallway --agent sac_her --seed 2 --steps 200000 --threads 1 --out runs/ablation_dubins_sac_her_uniform_starts/sac_her_s2 --force --config src/config/ablations/uniform_starts.yaml
    start: 2026-12-22T00:21:16Z
    end: 2026-12-22T00:36:13Z
