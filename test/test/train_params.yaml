# Hyper-parameters train.test gives agent_node with <rosparam command="load">: nested maps become ~sac/gamma and so
# on; the test's gcp_train reference run applies the same keys as config.yaml overrides, and the two run folders
# must agree byte for byte.
sac:
  gamma: 0.97
her:
  relabel_prob: 0.7
