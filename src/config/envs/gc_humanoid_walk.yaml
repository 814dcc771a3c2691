# GC-Humanoid-Walk (paper sec. 5.1): MuJoCo's humanoid (Debian libmujoco-samples: 21 motors, 27 degrees of
# freedom, 16 bodies) walks to (x, y) targets on its empty floor. The observation follows Gymnasium
# Humanoid-v5's composition; on this model it has 26 + 27 + 160 + 96 + 21 + 96 = 426 values (the paper's 348 is
# Gymnasium's own humanoid model, with 17 motors and 13 bodies).
name: gc_humanoid_walk
type: gc_humanoid
model: humanoid/humanoid.xml   # under MuJoCo's model folder (/usr/share/mujoco/model; GCP_MUJOCO_MODELS overrides)
frame_skip: 3             # MuJoCo steps (0.005 s each) per environment step: 0.015 s, as in Gymnasium's Humanoid
healthy_height: [1.0, 2.0]  # torso z outside it: terminal, reward fall_reward
fall_reward: -10
goal_radius: 0.1
max_episode_steps: 1000
target_range: 5.0         # training targets uniform in [-5, 5]^2; the humanoid starts at (0, 0) facing them
reset_noise: 0.01         # training starts: joint angles and velocities +- 0.01 (Gymnasium's convention)
obs_scale:                # the networks see each block divided by this
  qpos: 1
  qvel: 10
  cinert: 1
  cvel: 10
  actuator: 100
  contact: 100
planner:
  type: line              # evenly spaced points from the torso to the target
  goal_spacing: 0.5
eval:                     # 16 targets on a circle around the start, which is always (0, 0) facing the target
  count: 16
  radius: 2.0
sac:                      # paper Table 5, GC-Humanoid-Walk column
  hidden: [512, 512, 512]
  gamma: 0.98
  actor_lr: 3.0e-4
  critic_lr: 3.0e-4
  alpha_lr: 5.0e-3
  batch_size: 256
sac_her_gamma: 0.995
train:
  steps: 20000000         # the paper's budget (about 20M steps); see docs/results/gc_humanoid_walk.md
  random_steps: 50000
  eval_every: 50000
  eval_episodes: 1
