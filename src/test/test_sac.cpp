// SAC behaviour: it learns a one-step continuous bandit, tunes the temperature, moves targets by tau,
// and a checkpoint round trip gives the same policy.
#include <gtest/gtest.h>

#include <cstdlib>

#include <sstream>

#include "gcp_core/sac/sac.h"

using namespace gcp::core;

namespace {
/// One-step episodes (always terminal) with reward -(a - 0.4)^2 + 1: the optimum is a = 0.4.
SacBatch banditBatch(Sac& sac, int n, Rng& rng) {
  SacBatch b;
  b.input = Matrix::Ones(1, n);
  b.next_input = b.input;
  b.action = sac.act(b.input, false, rng);
  for (Eigen::Index k = 0; k < n / 2; ++k) b.action(0, k) = static_cast<float>(rng.uniform(-1, 1));  // keep exploring
  b.reward = (1.0f - (b.action.array() - 0.4f).square()).transpose();
  b.terminal = Vector::Ones(n);
  return b;
}
}  // namespace

TEST(SacLearning, SolvesAContinuousBandit) {
  std::srand(1);  // Matrix::Random draws from std::rand
  Rng rng(11);
  SacConfig cfg;
  cfg.hidden = {32, 32};
  cfg.batch_size = 64;
  Sac sac(1, 1, cfg, rng);
  for (int i = 0; i < 1500; ++i) sac.update(banditBatch(sac, cfg.batch_size, rng), rng);
  const float a = sac.act(Matrix::Ones(1, 1), true, rng)(0, 0);
  EXPECT_NEAR(a, 0.4f, 0.1f);
  // Q of the optimum beats Q of a poor action
  EXPECT_GT(sac.q(Matrix::Ones(1, 1), Matrix::Constant(1, 1, 0.4f))[0], sac.q(Matrix::Ones(1, 1), Matrix::Constant(1, 1, -0.8f))[0] + 0.5f);
}

TEST(SacLearning, TemperatureMovesTowardsTheTargetEntropy) {
  std::srand(1);  // Matrix::Random draws from std::rand
  // target entropy -dim(A) = -1: a wide policy (log std in [0, 1]) must cool, a narrow one (log std in
  // [-6, -4]) must heat up
  for (const bool wide : {true, false}) {
    Rng rng(12);
    SacConfig cfg;
    cfg.hidden = {16};
    cfg.log_std_min = wide ? 0.f : -6.f;
    cfg.log_std_max = wide ? 1.f : -4.f;
    Sac sac(1, 1, cfg, rng);
    SacStats st;
    for (int i = 0; i < 50; ++i) st = sac.update(banditBatch(sac, 32, rng), rng);
    if (wide) {
      EXPECT_GT(st.entropy, -1.0f);
      EXPECT_LT(sac.alpha(), 0.85f);
    } else {
      EXPECT_LT(st.entropy, -1.0f);
      EXPECT_GT(sac.alpha(), 1.15f);
    }
  }
}

TEST(SacLearning, TargetEntropyScalesWithTheActionDimensions) {
  Rng rng(3);
  SacConfig cfg;
  cfg.hidden = {8};
  EXPECT_FLOAT_EQ(Sac(4, 2, cfg, rng).targetEntropy(), -2.f);  // SAC's -dim(A)
  cfg.target_entropy_per_dim = -0.5f;
  EXPECT_FLOAT_EQ(Sac(4, 2, cfg, rng).targetEntropy(), -1.f);  // jaxrl's -dim(A) / 2
  // a 1-D policy with log std near -2 has an entropy near -0.75: a target of -1 cools it, one of -0.25 heats it
  cfg.log_std_min = -2.05f;
  cfg.log_std_max = -1.95f;
  for (const float per_dim : {-1.f, -0.25f}) {
    cfg.target_entropy_per_dim = per_dim;
    Sac sac(1, 1, cfg, rng);
    for (int i = 0; i < 50; ++i) sac.update(banditBatch(sac, 32, rng), rng);
    if (per_dim < -0.5f)
      EXPECT_LT(sac.alpha(), 0.85f) << per_dim;
    else
      EXPECT_GT(sac.alpha(), 1.15f) << per_dim;
  }
}

TEST(SacCheckpoint, RoundTripKeepsThePolicy) {
  std::srand(1);  // Matrix::Random draws from std::rand
  Rng rng(13);
  SacConfig cfg;
  cfg.hidden = {8};
  Sac a(3, 2, cfg, rng), b(3, 2, cfg, rng);
  for (int i = 0; i < 5; ++i) {
    SacBatch batch;
    batch.input = Matrix::Random(3, 16);
    batch.next_input = Matrix::Random(3, 16);
    batch.action = Matrix::Random(2, 16);
    batch.reward = Vector::Random(16);
    batch.terminal = Vector::Zero(16);
    a.update(batch, rng);
  }
  std::stringstream ss;
  a.save(ss);
  b.load(ss);
  const Matrix x = Matrix::Random(3, 5);
  EXPECT_EQ((a.act(x, true, rng) - b.act(x, true, rng)).norm(), 0.0f);
  EXPECT_FLOAT_EQ(a.alpha(), b.alpha());
}

TEST(SacCheckpoint, RefusesAMismatchedNetwork) {
  std::srand(1);  // Matrix::Random draws from std::rand
  Rng rng(14);
  SacConfig small, big;
  small.hidden = {8};
  big.hidden = {16};
  Sac a(3, 1, small, rng), b(3, 1, big, rng);
  std::stringstream ss;
  a.save(ss);
  EXPECT_THROW(b.load(ss), UsageError);
}

TEST(SacLearning, TargetsAreClippedToTheLargestReturnGiven) {
  // one-step episodes with reward 1: the critic learns Q = 1, or 0.5 where the batch says no return exceeds 0.5
  for (const bool clip : {false, true}) {
    Rng rng(4);
    SacConfig cfg;
    cfg.hidden = {16};
    cfg.critic_lr = 3e-3f;
    Sac sac(1, 1, cfg, rng);
    for (int i = 0; i < 400; ++i) {
      SacBatch b = banditBatch(sac, 32, rng);
      b.reward.setOnes();
      if (clip) b.target_max = Vector::Constant(32, 0.5f);
      sac.update(b, rng);
    }
    const Vector q = sac.q(Matrix::Ones(1, 1), Matrix::Zero(1, 1));
    EXPECT_NEAR(q[0], clip ? 0.5f : 1.0f, 0.1f) << "clip " << clip;
  }
}
