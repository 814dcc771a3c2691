#pragma once
#include <vector>

namespace gcp::core {

/// SAC hyper-parameters; defaults are the paper's Table 5 (Dubins column) and CleanRL's SAC.
struct SacConfig {
  std::vector<int> hidden{256, 256};  ///< hidden layer sizes of actor and critics
  float gamma = 0.98f;                ///< discount factor
  float actor_lr = 3e-4f;             ///< policy learning rate
  float critic_lr = 3e-4f;            ///< Q learning rate
  float alpha_lr = 5e-3f;             ///< temperature learning rate
  float tau = 0.005f;                 ///< Polyak factor of the target critics
  int batch_size = 256;               ///< transitions per gradient update
  float init_alpha = 1.0f;            ///< initial temperature
  float log_std_min = -5.0f;          ///< lower bound of the policy's log standard deviation
  float log_std_max = 2.0f;           ///< upper bound of the policy's log standard deviation
  bool auto_alpha = true;             ///< learn the temperature towards the target entropy
  /// Target entropy per action dimension: -1 gives SAC's -dim(A) (Haarnoja et al. 2018); jaxrl's SAC, which the
  /// xpag library wraps, uses -dim(A) / 2 (-0.5).
  float target_entropy_per_dim = -1.0f;
};

}  // namespace gcp::core
