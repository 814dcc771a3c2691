# Dubins Hallway (paper sec. 5.1): a kinematic car in a 1-cell-wide hallway (x from 0 to 11) with a
# cross junction at x = 3.5 and x = 7.5 (a branch up and a branch down at each). The car turns with
# radius speed / max_turn_rate = 0.75, so its turn diameter (1.5) exceeds the corridor width (1.0):
# entering a branch needs preparing on the opposite side of the hallway before the junction, and the side
# depends on the goal after the junction. A car that reaches a junction's centre waypoint heading along
# the hallway cannot enter either branch (it would have to start its turn 0.25 before the centre).
name: dubins_hallway
map:
  cell_size: 1.0
  # '#' wall, '.' free; row 0 is the top (y from 6 to 7); (0, 0) is the bottom-left corner
  grid: |
    ############
    ###.###.####
    ###.###.####
    ...........#
    ###.###.####
    ###.###.####
    ############
dynamics:
  speed: 0.25          # distance per step
  max_turn_rate: 0.333333  # rad per step at action +-1 (turn radius 0.75)
  substeps: 5          # integration and goal checks per step
goal_radius: 0.1
max_episode_steps: 50
start_margin: 0.1      # training starts and goals keep this distance from walls
start_heading: corridor  # training starts face along a corridor axis with >= 1.0 free ahead (uniform: any heading)
start_heading_jitter: 0.25  # +- rad added to that axis
planner:
  type: graph
  goal_spacing: 3.0    # the plan has a goal at least every 3.0 along the route
  nodes:               # corridor centres: hallway, the two junctions, branch ends
    - [0.5, 3.5]       # 0 hallway start
    - [3.5, 3.5]       # 1 junction A
    - [5.5, 3.5]       # 2 hallway
    - [7.5, 3.5]       # 3 junction B
    - [9.5, 3.5]       # 4 hallway
    - [10.5, 3.5]      # 5 hallway end
    - [3.5, 5.2]       # 6 branch A up
    - [3.5, 1.8]       # 7 branch A down
    - [7.5, 5.2]       # 8 branch B up
    - [7.5, 1.8]       # 9 branch B down
  edges: [[0, 1], [1, 2], [2, 3], [3, 4], [4, 5], [1, 6], [1, 7], [3, 8], [3, 9]]
eval:
  start: [0.5, 3.5, 0.0]   # x y theta: hallway start, facing along it (+x); 40 steps from the far end
  goals:                   # two up, two down, one straight on
    - [3.5, 5.2]
    - [3.5, 1.8]
    - [7.5, 5.2]
    - [7.5, 1.8]
    - [10.5, 3.5]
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
