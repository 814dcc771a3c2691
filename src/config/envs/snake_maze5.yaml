# SnakeMaze5 (paper sec. 5.1): a MuJoCo point mass in a serpentine maze of five corridors (unit cells, one cell
# wide, walls one cell thick). The route from the start area (bottom-left) to the hardest goal (top-right) runs
# 28 along the corridors. The velocity limit is 10 instead of the usual 5 (paper footnote): at 10 the 1 kg ball
# needs 0.5 to stop under the full 100 N (at 5: 0.125), so turns in the 1-wide corridors have to be anticipated.
# At full speed the route takes 280 steps; the paper reports 335 for GCP-2 in its maze. (D4RL's 4.19 kg ball,
# density 1000 at radius 0.1, needs 2 to stop; with friction 1 and 1000-step training episodes two seeds stayed
# at success 0 up to 52.5k steps; frictionless, seed 0 reached 1.0 at 52.5k and seed 3 peaked at 0.6.)
# Contacts are frictionless, as in the D4RL / Gymnasium-Robotics point-maze model the paper's maze comes from
# (condim 1). With friction 1 a ball pressed against a corridor wall stays there unless the force along the wall
# beats the force into it, and GCP-2 got stuck that way: seeds 0 and 2 never left success 0 within 60k steps.
name: snake_maze5
type: point_maze          # the environment class; a new maze only needs a new map and graph
map:
  cell_size: 1.0
  # '#' wall, '.' free; row 0 is the top; (0, 0) is the bottom-left corner
  grid: |
    #######
    #.....#
    #.#####
    #.....#
    #####.#
    #.....#
    #.#####
    #.....#
    #####.#
    #.....#
    #######
ball:
  radius: 0.25            # more than a step's travel at the speed limit (0.1) plus the contact's give: MuJoCo
                          # finds a contact at the start of a step, so at 0.1 a ball at full speed can end a step
                          # with its centre inside a wall (the achieved goal is then the nearest free point)
  mass: 1.0               # kg: 100 m/s^2 at full thrust
  friction: 0             # frictionless contacts (MuJoCo condim 1); > 0: sliding friction of ball and walls
dynamics:
  timestep: 0.01          # MuJoCo step (s)
  substeps: 1             # MuJoCo steps per environment step; goals are checked after each
  gear: 100               # motor force = 100 N x ctrl, ctrl in [-1, 1]
  damping: 1
  max_speed: 10           # |vx|, |vy| clipped to this before each MuJoCo step
goal_radius: 0.45
max_episode_steps: 1000    # evaluation episodes (the route takes 280 steps at full speed)
train_episode_steps: 300   # training episodes (random start and goal): more, shorter episodes
start_margin: 0.3         # training starts and goals keep this distance from walls
planner:
  type: graph
  goal_spacing: 2.0       # a goal at least every 2 along the route
  join: edges          # start and goal join the graph anywhere on an edge (nodes: only at nodes, the old rule)
  nodes:                  # corridor ends, in route order from the start area
    - [1.5, 1.5]
    - [5.5, 1.5]
    - [5.5, 3.5]
    - [1.5, 3.5]
    - [1.5, 5.5]
    - [5.5, 5.5]
    - [5.5, 7.5]
    - [1.5, 7.5]
    - [1.5, 9.5]
    - [5.5, 9.5]
  edges: [[0, 1], [1, 2], [2, 3], [3, 4], [4, 5], [5, 6], [6, 7], [7, 8], [8, 9]]
ompl:                     # used with --planner ompl (gcp_train, gcp_eval) or planner_type:=ompl (launch files)
  algorithm: RRTConnect   # or PRMstar, RRTstar, LazyPRMstar, BITstar, PRM, RRT
  time_limit: 0.5         # s per query; no exact path by then: the query fails with a message
  clearance: 0.3          # planned states keep this from walls
eval:
  start: [1.5, 1.5]       # x y, at rest: the start of the first corridor
  start_noise: 0.1        # each evaluation episode starts up to 0.1 away in x and y
  goals:
    - [5.5, 9.5]          # the hardest goal: the far end of the fifth corridor
sac:                      # paper Table 5, SnakeMaze5 column
  hidden: [512, 512]
  gamma: 0.99
  actor_lr: 3.0e-4
  critic_lr: 3.0e-4
  alpha_lr: 5.0e-3
  batch_size: 256
sac_her_gamma: 0.995      # SAC+HER on the final goal (paper A.3)
train:
  steps: 60000
  random_steps: 5000
  eval_every: 2500
  eval_episodes: 10
  # Ours, not the paper's (issue 10; docs/results/issue10_probes.md, sections 8 to 11): five-step TD targets, and
  # every target clipped to what its goals can pay (1 where bg = fg, 2 otherwise). With the paper's one-step
  # targets, GCP-2 reaches 1.0 and then stalls at rest beside a goal, valuing that state above any return two goals
  # can pay; with five-step targets and only the bg = fg clip every one of ten seeds reached 1.0 and nine ended at
  # 1.0 (seed 9 at 0, seed 4 dipping); with every target clipped all ten hold 1.0 from 7.5k or 10k to 60k but for
  # single evaluations at 0.8 or 0.9 (docs/results/runs/ablation_snake_maze5/n_step5_clip_all/).
  # src/config/ablations/paper_targets.yaml restores the paper's targets.
  n_step: 5
  her:
    clip_final: true
    clip_all: true
