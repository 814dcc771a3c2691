# Dubins Hallway (paper sec. 5.1): a kinematic car in a hallway one cell (0.5) wide, x from 0 to 5.5,
# with a cross junction at x = 1.75 and x = 3.75 (a branch up and a branch down at each). The car turns
# with radius speed / max_turn_rate = 0.4, so its turn diameter (0.8) exceeds the corridor width (0.5):
# entering a branch needs preparing on the opposite side of the hallway before the junction, and the side
# depends on the goal after the junction. A car that reaches a junction's centre waypoint (radius 0.1)
# heading along the hallway cannot enter either branch: it would have to start its turn 0.15 before the
# centre, outside the goal radius (checked by exhaustive search in test_dubins.cpp).
name: dubins_hallway
map:
  cell_size: 0.5
  # '#' wall, '.' free; row 0 is the top (y from 3.0 to 3.5); (0, 0) is the bottom-left corner
  grid: |
    ############
    ###.###.####
    ###.###.####
    ...........#
    ###.###.####
    ###.###.####
    ############
dynamics:
  speed: 0.125         # distance per step
  max_turn_rate: 0.3125  # rad per step at action +-1 (turn radius 0.4)
  substeps: 5          # integration and goal checks per step
goal_radius: 0.1
max_episode_steps: 50
start_margin: 0.05     # training starts and goals keep this distance from walls
start_heading: corridor  # training starts face along a corridor axis with a free cell ahead (uniform: any heading)
start_heading_jitter: 0.25  # +- rad added to that axis
planner:
  type: graph
  goal_spacing: 1.5    # the plan has a goal at least every 1.5 (3 cells) along the route
  join: edges          # start and goal join the graph anywhere on an edge (nodes: only at nodes, the old rule)
  nodes:               # corridor centres: hallway, the two junctions, branch ends
    - [0.25, 1.75]     # 0 hallway start
    - [1.75, 1.75]     # 1 junction A
    - [2.75, 1.75]     # 2 hallway
    - [3.75, 1.75]     # 3 junction B
    - [4.75, 1.75]     # 4 hallway
    - [5.25, 1.75]     # 5 hallway end
    - [1.75, 2.6]      # 6 branch A up
    - [1.75, 0.9]      # 7 branch A down
    - [3.75, 2.6]      # 8 branch B up
    - [3.75, 0.9]      # 9 branch B down
  edges: [[0, 1], [1, 2], [2, 3], [3, 4], [4, 5], [1, 6], [1, 7], [3, 8], [3, 9]]
ompl:                      # used with --planner ompl (gcp_train, gcp_eval) or planner_type:=ompl (launch files)
  algorithm: RRTConnect    # or PRMstar, RRTstar, LazyPRMstar, BITstar, PRM, RRT
  time_limit: 0.5          # s per query; no exact path by then: the query fails with a message
  clearance: 0.15          # planned states keep this from walls (corridors are 0.5 wide)
eval:
  start: [0.25, 1.75, 0.0]  # x y theta: hallway start, facing along it (+x); 40 steps from the far end
  goals:                   # two up, two down, one straight on
    - [1.75, 2.6]
    - [1.75, 0.9]
    - [3.75, 2.6]
    - [3.75, 0.9]
    - [5.25, 1.75]
sac:                       # paper Table 5, Dubins column
  hidden: [256, 256]
  gamma: 0.98
  actor_lr: 3.0e-4
  critic_lr: 3.0e-4
  alpha_lr: 5.0e-3
  batch_size: 256
train:
  steps: 100000
  random_steps: 5000
  eval_every: 5000
  eval_episodes: 10
  # Ours, not the paper's (issue 10; docs/results/issue10_probes.md, section 7): a car stuck on a wall is an
  # absorbing state. Its TD target ends there, and its step is stored once, not the thirty-odd times its episode
  # (which runs on unchanged) repeats it. With the paper's bootstrapped targets the critic values crashing junction
  # starts at about 0.6 and the stuck car at 0.74 to 0.90 (their value is 0), and seeds 1 and 2 end at 0.84 and 0.80.
  # src/config/ablations/paper_targets.yaml restores the paper's targets.
  absorbing_terminal: true
  absorbing_once: true
  # Ours, not the paper's (issue 10; docs/results/issue10_probes.md, sections 14 and 15): a training start whose
  # plan's first goal lies more than 120 degrees from the car's heading is drawn again. The car cannot turn round in
  # a corridor, so such a task cannot be done: a third of the random starts were so, and 65% of the crashes came
  # from them. Ten seeds: docs/results/dubins_hallway.md; with uniform starts (src/config/ablations/
  # uniform_starts.yaml) seed 5 held only 0.91 over its last five evaluations (dubins_hallway_uniform_starts.md).
  redraw_behind_starts: true
