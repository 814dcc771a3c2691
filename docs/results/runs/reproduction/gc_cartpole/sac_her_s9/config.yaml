env: gc_cartpole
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
redraw_behind_starts: false
absorbing_terminal: false
absorbing_once: false
absorbing_weight: 1
n_step: 1
sac:
  hidden:
    - 256
    - 256
  gamma: 0.995000005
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
  name: gc_cartpole
  physics:
    gravity: 9.8
    mass_cart: 1.0
    mass_pole: 0.1
    half_length: 0.5
    force_mag: 10.0
    tau: 0.02
    substeps: 4
  theta_threshold_deg: 12
  goal_radius: 0.05
  max_episode_steps: 500
  target_range: 5.0
  start_noise: 0.05
  planner:
    type: line
    goal_spacing: 1.0
  eval:
    start: [0.0, 0.0, 0.0, 0.0]
    start_noise: 0.05
    goals:
      - [-4.0]
      - [4.0]
  sac:
    hidden: [256, 256]
    gamma: 0.99
    actor_lr: 3.0e-4
    critic_lr: 3.0e-4
    alpha_lr: 5.0e-3
    batch_size: 256
  sac_her_gamma: 0.995
  train:
    steps: 100000
    random_steps: 5000
    eval_every: 5000
    eval_episodes: 10
