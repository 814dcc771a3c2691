# GC-Cartpole (paper sec. 5.1 and appendix A.2): reach a target position on the track while balancing the pole.
# The classic cart-pole equations (Gym's CartPole constants) rather than a MuJoCo model: the paper's constants
# are those of the classic task, the equations reproduce it exactly, and they cost nothing next to the networks.
# The one change is the integration: explicit Euler in `substeps` steps of tau / substeps instead of one step
# of tau, so that goals (0.1 wide) are checked every 5 ms; substeps: 1 is the classic integrator.
name: gc_cartpole
physics:
  gravity: 9.8
  mass_cart: 1.0
  mass_pole: 0.1
  half_length: 0.5        # half the pole's length
  force_mag: 10.0         # N at action +-1
  tau: 0.02               # s per environment step
  substeps: 4
theta_threshold_deg: 12   # the classic failure angle (the seed's "0.12 degrees" is garbled)
goal_radius: 0.05         # reached when |x - target| < 0.05
max_episode_steps: 500
target_range: 5.0         # training targets uniform in [-5, 5], from x = 0
start_noise: 0.05         # training starts: xdot, theta, thetadot uniform in +-0.05 (Gym's convention)
planner:
  type: line              # waypoints along x
  goal_spacing: 1.0
eval:
  start: [0.0, 0.0, 0.0, 0.0]  # x xdot theta thetadot
  start_noise: 0.05       # added to xdot, theta, thetadot in each evaluation episode
  goals:                  # two targets far from the centre
    - [-4.0]
    - [4.0]
sac:                      # paper Table 5, GC-Cartpole column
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
