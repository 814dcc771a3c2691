#pragma once
#include <cstdint>

#include "gcp_core/util/rng.h"

namespace gcp::core {

/// The random streams of a run, derived from its seed so that each consumer is independent of the others.
struct RunRngs {
  explicit RunRngs(std::uint64_t seed) : init(seed * 5 + 0), env(seed * 5 + 1), act(seed * 5 + 2), learn(seed * 5 + 3) {}
  /// The stream of the evaluation at `step` (its own for the deterministic policy): an evaluation does not
  /// depend on the ones before it, so gcp_eval on a checkpoint repeats the run's evaluation at that step.
  static Rng eval(std::uint64_t seed, long step, bool deterministic) {
    // seed * 5 + 4 was the run's one evaluation stream; each evaluation now mixes in its step (Rng expands the
    // seed with splitmix64, so neighbouring values give unrelated streams)
    const std::uint64_t mix = 0x9E3779B97F4A7C15ULL * (2 * static_cast<std::uint64_t>(step) + (deterministic ? 2 : 1));
    return Rng((seed * 5 + 4) ^ mix);
  }
  Rng init, env, act, learn;
};

}  // namespace gcp::core
