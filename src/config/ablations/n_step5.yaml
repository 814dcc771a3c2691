# Five-step TD targets alone (n_step: 5; the paper's are one-step): see n_step5_clip_final.yaml.
n_step: 5
