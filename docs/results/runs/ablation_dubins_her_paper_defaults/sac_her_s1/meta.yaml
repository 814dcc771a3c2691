git: bab2194
build:
  type: Release
  flags: " -O3 -DNDEBUG -march=native -Wall -Wextra -Werror -Wno-deprecated-copy -Wno-class-memaccess -Wno-maybe-uninitialized"
cpu: AMD EPYC
threads: 1
sessions:
  - command: runs/ablation_dubins_her_paper_defaults/.bin/gcp_train --env dubins_hallway --agent sac_her --seed 1 --steps 200000 --threads 1 --out runs/ablation_dubins_her_paper_defaults/sac_her_s1 --force --config src/config/ablations/paper_targets.yaml --set redraw_behind_starts=false
    start: 2026-12-22T09:17:27Z
    end: 2026-12-22T09:41:22Z
