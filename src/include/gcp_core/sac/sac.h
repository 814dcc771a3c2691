#pragma once
#include <iosfwd>

#include "gcp_core/nn/mlp.h"
#include "gcp_core/sac/sac_config.h"

namespace gcp::core {

/// A batch of transitions as network inputs (one column per transition).
struct SacBatch {
  Matrix input;       ///< policy input at t (observation + conditioning goals)
  Matrix action;      ///< actions in [-1, 1]
  Vector reward;      ///< rewards r_t
  Vector terminal;    ///< 1 where the learning target does not bootstrap
  Matrix next_input;  ///< policy input at t + 1 (with the next conditioning goals)
  Vector target_max;  ///< largest return possible from each transition (the target is clipped to it); empty: none
  Vector discount;    ///< factor of the bootstrapped value per sample (gamma^m of an m-step return); empty: gamma
};

/// Figures of one gradient update, for logs.
struct SacStats {
  float critic_loss = 0, actor_loss = 0, alpha = 0, entropy = 0, q_mean = 0;
};

/// The Gaussian noise of one update: of the target's next actions (action_dim x B'), then of the actor's step
/// (action_dim x B), drawn in that order.
struct SacNoise {
  Matrix next, cur;
};

/// Soft Actor-Critic: twin critics with Polyak targets, tanh-squashed Gaussian actor, learned temperature.
class Sac {
 public:
  Sac(int input_dim, int action_dim, const SacConfig& config, Rng& rng);

  /// Actions (action_dim x B) for policy inputs (input_dim x B): sampled, or tanh(mean) when deterministic.
  Matrix act(const Matrix& input, bool deterministic, Rng& rng);
  /// Minimum of the twin critics Q(s, a) for a batch.
  Vector q(const Matrix& input, const Matrix& action);
  /// One gradient step on critics, actor and temperature, then the target update: update(batch, drawNoise(...)).
  SacStats update(const SacBatch& batch, Rng& rng);
  /// All an update takes from the random stream, for a batch of `batch`'s sizes.
  SacNoise drawNoise(const SacBatch& batch, Rng& rng) const;
  /// The update with its noise drawn beforehand.
  SacStats update(const SacBatch& batch, const SacNoise& drawn);

  float alpha() const { return std::exp(log_alpha_); }
  /// The entropy the temperature is tuned towards: target_entropy_per_dim x dim(A).
  float targetEntropy() const { return target_entropy_; }
  int inputDim() const { return input_dim_; }
  int actionDim() const { return action_dim_; }
  const SacConfig& config() const { return config_; }
  Mlp& actor() { return actor_; }
  Mlp& critic(int i) { return critics_[i]; }
  /// Critic input [policy input; action].
  Matrix criticInput(const Matrix& input, const Matrix& action) const;

  /// Networks, targets, optimiser moments and temperature into a state file; load checks every shape against the
  /// networks this Sac was built with.
  void save(StateWriter& w) const;
  void load(StateReader& r);
  /// The unversioned stream of checkpoints written before state files (GCPCKPT1), read for older run folders.
  void save(std::ostream& os) const;
  void load(std::istream& is);

  /// Squashed-Gaussian sample with everything the actor gradient needs; public for gradient tests.
  struct Sample {
    Matrix action, mean, log_std, raw_log_std, std, eps;
    Vector log_prob;
  };
  /// Sample actions for a batch given fixed noise eps (action_dim x B), into the actor's own cache.
  Sample sampleWithNoise(const Matrix& input, const Matrix& eps);
  /// The same into `cache` (the actor's weights are only read).
  Sample sampleWithNoise(const Matrix& input, const Matrix& eps, MlpCache& cache) const;
  /// Gradient of the actor loss mean(alpha * logp - min Q) w.r.t. the actor's output, for a sample.
  Matrix actorOutputGrad(const Matrix& input, const Sample& s, float* loss);
  /// Actor loss for fixed noise; with grad, the actor's parameter gradients are set to its gradient.
  float actorLoss(const Matrix& input, const Matrix& eps, bool grad, Vector* log_prob = nullptr);
  /// Critic i's loss mean((Q_i(x) - y)^2) on critic inputs x; with grad, its parameter gradients are set.
  float criticLoss(int i, const Matrix& x, const Eigen::RowVectorXf& y, bool grad, float* q_mean = nullptr);

 private:
  Matrix noise(Eigen::Index cols, Rng& rng) const;
  /// Actor loss of sample s (its forward pass in actor_cache_); with grad, the actor's gradients are set to its gradient.
  float actorStep(const Sample& s, const Matrix& input, bool grad);

  int input_dim_, action_dim_;
  SacConfig config_;
  Mlp actor_;
  MlpCache actor_cache_, next_cache_;  ///< the actor's passes at t and at t + 1 of an update
  Mlp critics_[2], targets_[2];
  Adam actor_opt_, critic_opt_[2];
  float log_alpha_;
  ScalarAdam alpha_opt_;
  float target_entropy_;
};

}  // namespace gcp::core
