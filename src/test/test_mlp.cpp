// Finite-difference checks of the hand-written backward passes (per layer type and for the SAC losses).
#include <gtest/gtest.h>

#include <cstdlib>

#include <cmath>
#include <functional>

#include "gcp_core/nn/mlp.h"
#include "gcp_core/sac/sac.h"

using namespace gcp::core;

namespace {

/// Central difference of f w.r.t. one float; double accumulation in f keeps float32 noise low.
double numericGrad(float& p, const std::function<double()>& f, float h = 1e-3f) {
  const float keep = p;
  p = keep + h;
  const double up = f();
  p = keep - h;
  const double down = f();
  p = keep;
  return (up - down) / (2.0 * h);
}

/// Numeric and analytic gradients agree to 1% relative plus 1e-3 absolute (float32 central differences).
bool disagree(double num, double ana) { return std::abs(num - ana) > 1e-2 * std::max(std::abs(num), std::abs(ana)) + 1e-3; }

/// Check every weight, bias and input gradient of a network under loss sum(out .* r).
void checkNetwork(const std::vector<int>& hidden) {
  std::srand(1);
  Rng rng(3);
  Mlp net(4, hidden, 3, rng);
  Matrix x = Matrix::Random(4, 6);
  const Matrix r = Matrix::Random(3, 6);
  auto loss = [&] { return static_cast<double>((net.forward(x).cast<double>().array() * r.cast<double>().array()).sum()); };
  net.zeroGrad();
  net.forward(x);
  Matrix dx;
  net.backward(r, &dx);
  int checked = 0, bad = 0;
  for (auto& l : net.layers()) {
    for (Eigen::Index k = 0; k < l.w.size(); ++k, ++checked) bad += disagree(numericGrad(l.w.data()[k], loss), l.gw.data()[k]);
    for (Eigen::Index k = 0; k < l.b.size(); ++k, ++checked) bad += disagree(numericGrad(l.b.data()[k], loss), l.gb.data()[k]);
  }
  for (Eigen::Index k = 0; k < x.size(); ++k, ++checked) bad += disagree(numericGrad(x.data()[k], loss), dx.data()[k]);
  // a ReLU kink inside +-h can spoil a central difference; the analytic gradient must match the rest
  EXPECT_LE(bad, 1) << bad << " of " << checked << " gradients disagree";
  EXPECT_GT(checked, 20);
}

}  // namespace

TEST(MlpGradient, LinearLayerMatchesFiniteDifferences) { checkNetwork({}); }

TEST(MlpGradient, ReluLayersMatchFiniteDifferences) { checkNetwork({16, 8}); }

TEST(MlpGradient, BackwardAccumulatesUntilZeroGrad) {
  std::srand(1);  // Matrix::Random draws from std::rand
  Rng rng(1);
  Mlp net(2, {4}, 1, rng);
  const Matrix x = Matrix::Random(2, 3), d = Matrix::Ones(1, 3);
  net.zeroGrad();
  net.forward(x);
  net.backward(d, nullptr);
  const Matrix once = net.layers()[0].gw;
  net.forward(x);
  net.backward(d, nullptr);
  EXPECT_NEAR((net.layers()[0].gw - 2 * once).norm(), 0.0, 1e-5);
  net.zeroGrad();
  EXPECT_EQ(net.layers()[0].gw.norm(), 0.0f);
}

TEST(AdamTest, MinimisesAQuadratic) {
  std::srand(1);  // Matrix::Random draws from std::rand
  Rng rng(2);
  Mlp net(1, {}, 1, rng);
  Adam opt(net, 0.05f);
  const Matrix x = Matrix::Ones(1, 1);
  for (int i = 0; i < 500; ++i) {  // minimise (w + b - 3)^2
    const float out = net.forward(x)(0, 0);
    net.zeroGrad();
    net.backward(Matrix::Constant(1, 1, 2 * (out - 3)), nullptr);
    opt.step(net);
  }
  EXPECT_NEAR(net.forward(x)(0, 0), 3.0f, 1e-2f);
}

TEST(SacGradient, CriticLossMatchesFiniteDifferences) {
  std::srand(1);  // Matrix::Random draws from std::rand
  Rng rng(5);
  SacConfig cfg;
  cfg.hidden = {8, 8};
  Sac sac(3, 2, cfg, rng);
  const Matrix x = Matrix::Random(5, 7);
  const Eigen::RowVectorXf y = Eigen::RowVectorXf::Random(7);
  sac.criticLoss(1, x, y, true);
  Mlp& c = sac.critic(1);
  const std::vector<Linear> grads = c.layers();
  auto loss = [&] { return static_cast<double>(sac.criticLoss(1, x, y, false)); };
  int bad = 0, checked = 0;
  for (std::size_t li = 0; li < c.layers().size(); ++li)
    for (Eigen::Index k = 0; k < c.layers()[li].w.size(); ++k, ++checked)
      bad += disagree(numericGrad(c.layers()[li].w.data()[k], loss), grads[li].gw.data()[k]);
  EXPECT_LE(bad, 1) << bad << " of " << checked;
}

TEST(SacGradient, ActorLossMatchesFiniteDifferences) {
  std::srand(1);  // Matrix::Random draws from std::rand
  // the full actor loss alpha * log pi(a|s) - min(Q1, Q2)(s, a) through the tanh-squashed reparameterisation
  Rng rng(7);
  SacConfig cfg;
  cfg.hidden = {8, 8};
  cfg.init_alpha = 0.5f;
  Sac sac(3, 2, cfg, rng);
  const Matrix input = Matrix::Random(3, 9);
  Matrix eps(2, 9);
  for (Eigen::Index k = 0; k < eps.size(); ++k) eps.data()[k] = static_cast<float>(rng.normal());
  sac.actorLoss(input, eps, true);
  Mlp& a = sac.actor();
  const std::vector<Linear> grads = a.layers();
  auto loss = [&] { return static_cast<double>(sac.actorLoss(input, eps, false)); };
  int bad = 0, checked = 0;
  for (std::size_t li = 0; li < a.layers().size(); ++li) {
    for (Eigen::Index k = 0; k < a.layers()[li].w.size(); ++k, ++checked)
      bad += disagree(numericGrad(a.layers()[li].w.data()[k], loss, 5e-3f), grads[li].gw.data()[k]);
    for (Eigen::Index k = 0; k < a.layers()[li].b.size(); ++k, ++checked)
      bad += disagree(numericGrad(a.layers()[li].b.data()[k], loss, 5e-3f), grads[li].gb.data()[k]);
  }
  EXPECT_LE(bad, 2) << bad << " of " << checked;
}

TEST(SacSample, LogProbIsTheSquashedGaussianDensity) {
  std::srand(1);  // Matrix::Random draws from std::rand
  // 1-D: log pi(a) = log N(u; mu, sigma) - log(1 - tanh(u)^2 + 1e-6) with u = mu + sigma * eps
  Rng rng(9);
  SacConfig cfg;
  cfg.hidden = {4};
  Sac sac(2, 1, cfg, rng);
  const Matrix input = Matrix::Random(2, 4);
  const Matrix eps = Matrix::Random(1, 4);
  const Sac::Sample s = sac.sampleWithNoise(input, eps);
  for (int i = 0; i < 4; ++i) {
    const double mu = s.mean(0, i), sd = s.std(0, i), u = mu + sd * eps(0, i);
    const double logn = -0.5 * std::pow((u - mu) / sd, 2) - std::log(sd) - 0.5 * std::log(2 * M_PI);
    const double expect = logn - std::log(1 - std::pow(std::tanh(u), 2) + 1e-6);
    EXPECT_NEAR(s.log_prob[i], expect, 1e-4);
    EXPECT_NEAR(s.action(0, i), std::tanh(u), 1e-6);
    EXPECT_GE(s.log_std(0, i), cfg.log_std_min);
    EXPECT_LE(s.log_std(0, i), cfg.log_std_max);
  }
}
