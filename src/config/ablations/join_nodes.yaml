# The graph planner before issue 10: start and goal join the expert graph only at visible nodes.
env_config:
  planner:
    join: nodes
