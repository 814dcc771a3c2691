env: dubins_hallway
agent: sac_her
seed: 9
steps: 200000
random_steps: 5000
eval_every: 5000
eval_episodes: 10
buffer_capacity: 1000000
updates_per_step: 1
threads: 1
progress_seconds: 10
her:
  mode: both
  relabel_prob: 0.800000012
  sampling: transitions
  clip_final: false
  clip_all: false
goal_deltas: true
redraw_behind_starts: true
absorbing_terminal: true
absorbing_once: true
absorbing_weight: 1
n_step: 1
sac:
  hidden:
    - 256
    - 256
  gamma: 0.980000019
  actor_lr: 0.000300000014
  critic_lr: 0.000300000014
  alpha_lr: 0.00499999989
  tau: 0.00499999989
  batch_size: 256
  init_alpha: 1
  log_std_min: -5
  log_std_max: 2
  auto_alpha: true
  target_entropy_per_dim: -1
env_config:
  name: dubins_hallway
  map:
    cell_size: 0.5
    grid: "############\n###.###.####\n###.###.####\n...........#\n###.###.####\n###.###.####\n############\n"
  dynamics:
    speed: 0.125
    max_turn_rate: 0.3125
    substeps: 5
  goal_radius: 0.1
  max_episode_steps: 50
  start_margin: 0.05
  start_heading: corridor
  start_heading_jitter: 0.25
  planner:
    type: graph
    goal_spacing: 1.5
    join: edges
    nodes:
      - [0.25, 1.75]
      - [1.75, 1.75]
      - [2.75, 1.75]
      - [3.75, 1.75]
      - [4.75, 1.75]
      - [5.25, 1.75]
      - [1.75, 2.6]
      - [1.75, 0.9]
      - [3.75, 2.6]
      - [3.75, 0.9]
    edges: [[0, 1], [1, 2], [2, 3], [3, 4], [4, 5], [1, 6], [1, 7], [3, 8], [3, 9]]
  ompl:
    algorithm: RRTConnect
    time_limit: 0.5
    clearance: 0.15
  eval:
    start: [0.25, 1.75, 0.0]
    goals:
      - [1.75, 2.6]
      - [1.75, 0.9]
      - [3.75, 2.6]
      - [3.75, 0.9]
      - [5.25, 1.75]
  sac:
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
    absorbing_terminal: true
    absorbing_once: true
    redraw_behind_starts: true
