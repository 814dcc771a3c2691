#pragma once
#include <iosfwd>
#include <vector>

#include "gcp_core/util/rng.h"
#include "gcp_core/util/state_file.h"
#include "gcp_core/util/types.h"

namespace gcp::core {

/// One affine layer y = W x + b with its gradient accumulators.
struct Linear {
  Matrix w, gw;  ///< out x in
  Vector b, gb;  ///< out
};

/// The activations of one forward pass, kept for the backward pass that follows it. Several caches let one
/// network run several forward passes at once (on other threads), each with its own backward pass.
struct MlpCache {
  std::vector<Matrix> acts;  ///< acts[i] = input of layer i (post-ReLU); acts.back() = output
  Matrix delta, delta_next;  ///< backward-pass work space, kept so that a batch of the same size allocates nothing
};

/// Fully connected ReLU network; activations cached by forward() for the next backward().
class Mlp {
 public:
  Mlp() = default;
  /// Layers in -> hidden... -> out, initialised like PyTorch's Linear (U(-1/sqrt(in), 1/sqrt(in))).
  Mlp(int in, const std::vector<int>& hidden, int out, Rng& rng);

  /// Forward pass over a batch (in x B); returns the output (out x B), valid until the next call.
  const Matrix& forward(const Matrix& x) { return forward(x, cache_); }
  /// The same into another cache; reads the weights only, so passes into distinct caches may run at once.
  const Matrix& forward(const Matrix& x, MlpCache& cache) const;
  /// Backward pass for d loss / d output. Adds parameter gradients when accumulate is true;
  /// writes d loss / d input into dx when it is not null.
  void backward(const Matrix& dout, Matrix* dx, bool accumulate = true) { backward(dout, dx, accumulate, cache_); }
  /// The same for the forward pass held in `cache`.
  void backward(const Matrix& dout, Matrix* dx, bool accumulate, MlpCache& cache);
  /// Zero the gradient accumulators.
  void zeroGrad();
  /// this <- tau * other + (1 - tau) * this (Polyak averaging of target networks).
  void polyak(const Mlp& other, float tau);

  int inDim() const { return layers_.empty() ? 0 : static_cast<int>(layers_.front().w.cols()); }
  int outDim() const { return layers_.empty() ? 0 : static_cast<int>(layers_.back().w.rows()); }
  std::vector<Linear>& layers() { return layers_; }
  const std::vector<Linear>& layers() const { return layers_; }

  /// The weights into a state file, shapes first; load checks them against this network's (`name` in errors).
  void save(StateWriter& w) const;
  void load(StateReader& r, const std::string& name);
  /// The unversioned stream of checkpoints written before state files (read for older run folders).
  void save(std::ostream& os) const;
  void load(std::istream& is);

 private:
  std::vector<Linear> layers_;
  MlpCache cache_;  ///< the cache of forward(x) and backward(dout, dx, accumulate)
};

/// Adam over every weight and bias of one network.
class Adam {
 public:
  Adam() = default;
  Adam(const Mlp& net, float lr, float beta1 = 0.9f, float beta2 = 0.999f, float eps = 1e-8f);
  /// Apply one step with the gradients accumulated in net.
  void step(Mlp& net);
  /// Step count and moments (state file; shapes checked against the network's, `name` in errors).
  void save(StateWriter& w) const;
  void load(StateReader& r, const std::string& name);
  /// The unversioned stream of older checkpoints.
  void save(std::ostream& os) const;
  void load(std::istream& is);

 private:
  float lr_ = 3e-4f, beta1_ = 0.9f, beta2_ = 0.999f, eps_ = 1e-8f;
  long t_ = 0;
  std::vector<Matrix> mw_, vw_;
  std::vector<Vector> mb_, vb_;
};

/// Adam on one scalar parameter (the SAC temperature's log).
struct ScalarAdam {
  float lr = 5e-3f, m = 0.f, v = 0.f;
  long t = 0;
  /// Returns the updated parameter.
  float step(float param, float grad);
};

}  // namespace gcp::core
