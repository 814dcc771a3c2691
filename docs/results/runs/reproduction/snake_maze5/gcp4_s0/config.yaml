env: snake_maze5
agent: gcp4
seed: 0
steps: 150000
random_steps: 5000
eval_every: 2500
eval_episodes: 10
buffer_capacity: 1000000
updates_per_step: 1
threads: 1
progress_seconds: 10
her:
  mode: both
  relabel_prob: 0.800000012
  sampling: transitions
  clip_final: true
  clip_all: true
goal_deltas: true
redraw_behind_starts: false
absorbing_terminal: false
absorbing_once: false
absorbing_weight: 1
n_step: 5
sac:
  hidden:
    - 512
    - 512
  gamma: 0.99000001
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
  name: snake_maze5
  type: point_maze
  map:
    cell_size: 1.0
    grid: "#######\n#.....#\n#.#####\n#.....#\n#####.#\n#.....#\n#.#####\n#.....#\n#####.#\n#.....#\n#######\n"
  ball:
    radius: 0.25
    mass: 1.0
    friction: 0
  dynamics:
    timestep: 0.01
    substeps: 1
    gear: 100
    damping: 1
    max_speed: 10
  goal_radius: 0.45
  max_episode_steps: 1000
  train_episode_steps: 300
  start_margin: 0.3
  planner:
    type: graph
    goal_spacing: 2.0
    join: edges
    nodes:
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
  ompl:
    algorithm: RRTConnect
    time_limit: 0.5
    clearance: 0.3
  eval:
    start: [1.5, 1.5]
    start_noise: 0.1
    goals:
      - [5.5, 9.5]
  sac:
    hidden: [512, 512]
    gamma: 0.99
    actor_lr: 3.0e-4
    critic_lr: 3.0e-4
    alpha_lr: 5.0e-3
    batch_size: 256
  sac_her_gamma: 0.995
  train:
    steps: 60000
    random_steps: 5000
    eval_every: 2500
    eval_episodes: 10
    n_step: 5
    her:
      clip_final: true
      clip_all: true
