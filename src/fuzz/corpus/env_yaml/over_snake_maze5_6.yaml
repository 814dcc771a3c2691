train_episode_steps: 100
