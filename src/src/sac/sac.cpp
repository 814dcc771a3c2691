#include "gcp_core/sac/sac.h"

#include "gcp_core/util/lanes.h"

#include <cmath>
#include <istream>
#include <ostream>
#include <stdexcept>

namespace gcp::core {
namespace {
constexpr float kTanhEps = 1e-6f;  // keeps log(1 - tanh^2) finite at saturation
const float kHalfLog2Pi = 0.5f * std::log(2.0f * static_cast<float>(M_PI));
}  // namespace

Sac::Sac(int input_dim, int action_dim, const SacConfig& config, Rng& rng)
    : input_dim_(input_dim),
      action_dim_(action_dim),
      config_(config),
      actor_(input_dim, config.hidden, 2 * action_dim, rng),
      log_alpha_(std::log(config.init_alpha)),
      target_entropy_(config.target_entropy_per_dim * static_cast<float>(action_dim)) {
  for (int i = 0; i < 2; ++i) {
    critics_[i] = Mlp(input_dim + action_dim, config.hidden, 1, rng);
    targets_[i] = critics_[i];
    critic_opt_[i] = Adam(critics_[i], config.critic_lr);
  }
  actor_opt_ = Adam(actor_, config.actor_lr);
  alpha_opt_.lr = config.alpha_lr;
}

Matrix Sac::criticInput(const Matrix& input, const Matrix& action) const {
  Matrix x(input_dim_ + action_dim_, input.cols());
  x.topRows(input_dim_) = input;
  x.bottomRows(action_dim_) = action;
  return x;
}

Matrix Sac::noise(Eigen::Index cols, Rng& rng) const {
  Matrix eps(action_dim_, cols);
  for (Eigen::Index k = 0; k < eps.size(); ++k) eps.data()[k] = static_cast<float>(rng.normal());
  return eps;
}

Sac::Sample Sac::sampleWithNoise(const Matrix& input, const Matrix& eps) { return sampleWithNoise(input, eps, actor_cache_); }

Sac::Sample Sac::sampleWithNoise(const Matrix& input, const Matrix& eps, MlpCache& cache) const {
  const Matrix& out = actor_.forward(input, cache);
  Sample s;
  s.mean = out.topRows(action_dim_);
  s.raw_log_std = out.bottomRows(action_dim_);
  const float lo = config_.log_std_min, hi = config_.log_std_max;
  s.log_std = (lo + 0.5f * (hi - lo) * (s.raw_log_std.array().tanh() + 1.0f)).matrix();
  s.std = s.log_std.array().exp().matrix();
  s.eps = eps;
  const Matrix u = s.mean + s.std.cwiseProduct(eps);
  s.action = u.array().tanh().matrix();
  const Eigen::ArrayXXf per_dim = -0.5f * eps.array().square() - s.log_std.array() - kHalfLog2Pi -
                                  (1.0f - s.action.array().square() + kTanhEps).log();
  s.log_prob = per_dim.colwise().sum().transpose();
  return s;
}

Matrix Sac::act(const Matrix& input, bool deterministic, Rng& rng) {
  if (deterministic) return actor_.forward(input).topRows(action_dim_).array().tanh().matrix();
  return sampleWithNoise(input, noise(input.cols(), rng)).action;
}

Vector Sac::q(const Matrix& input, const Matrix& action) {
  const Matrix x = criticInput(input, action);
  const Vector q1 = critics_[0].forward(x).row(0).transpose();
  const Vector q2 = critics_[1].forward(x).row(0).transpose();
  return q1.cwiseMin(q2);
}

Matrix Sac::actorOutputGrad(const Matrix& input, const Sample& s, float* loss) {
  const auto n = static_cast<float>(input.cols());
  const float alpha = this->alpha();
  const Matrix x = criticInput(input, s.action);
  Eigen::RowVectorXf q1, q2;
  inTwoLanes(twoLanes(), [&] { q1 = critics_[0].forward(x); }, [&] { q2 = critics_[1].forward(x); });
  // d loss / d q_i for the critic that is the minimum of each column
  const Eigen::RowVectorXf pick1 = (q1.array() <= q2.array()).cast<float>();
  Matrix dx1, dx2;
  inTwoLanes(twoLanes(), [&] { critics_[0].backward(Matrix(-pick1 / n), &dx1, false); },
             [&] { critics_[1].backward(Matrix(-(1.0f - pick1.array()).matrix() / n), &dx2, false); });
  const Matrix dloss_da = dx1.bottomRows(action_dim_) + dx2.bottomRows(action_dim_);
  if (loss != nullptr) *loss = (alpha * s.log_prob.transpose().array() - q1.array().min(q2.array())).mean();

  const Eigen::ArrayXXf a = s.action.array();
  const Eigen::ArrayXXf one_minus_a2 = 1.0f - a.square();
  const Eigen::ArrayXXf dlogp_du = 2.0f * a * one_minus_a2 / (one_minus_a2 + kTanhEps);
  const Eigen::ArrayXXf dloss_du = (alpha / n) * dlogp_du + dloss_da.array() * one_minus_a2;
  const Eigen::ArrayXXf dloss_dlogstd = -(alpha / n) + dloss_du * s.std.array() * s.eps.array();
  const float lo = config_.log_std_min, hi = config_.log_std_max;
  const Eigen::ArrayXXf th = s.raw_log_std.array().tanh();
  Matrix dout(2 * action_dim_, input.cols());
  dout.topRows(action_dim_) = dloss_du.matrix();
  dout.bottomRows(action_dim_) = (dloss_dlogstd * 0.5f * (hi - lo) * (1.0f - th.square())).matrix();
  return dout;
}

float Sac::criticLoss(int i, const Matrix& x, const Eigen::RowVectorXf& y, bool grad, float* q_mean) {
  const Eigen::RowVectorXf diff = critics_[i].forward(x) - y;
  const auto n = static_cast<float>(x.cols());
  if (q_mean != nullptr) *q_mean = (diff + y).mean();
  if (grad) {
    critics_[i].zeroGrad();
    critics_[i].backward(Matrix((2.0f / n) * diff), nullptr);
  }
  return diff.squaredNorm() / n;
}

float Sac::actorStep(const Sample& s, const Matrix& input, bool grad) {
  float loss = 0;
  const Matrix dout = actorOutputGrad(input, s, &loss);
  if (grad) {
    actor_.zeroGrad();
    actor_.backward(dout, nullptr, true, actor_cache_);  // actor_cache_ still holds the forward pass of `s`
  }
  return loss;
}

float Sac::actorLoss(const Matrix& input, const Matrix& eps, bool grad, Vector* log_prob) {
  const Sample s = sampleWithNoise(input, eps);
  const float loss = actorStep(s, input, grad);
  if (log_prob != nullptr) *log_prob = s.log_prob;
  return loss;
}

SacStats Sac::update(const SacBatch& b, Rng& rng) { return update(b, drawNoise(b, rng)); }

SacNoise Sac::drawNoise(const SacBatch& b, Rng& rng) const {
  SacNoise n;
  n.next = noise(b.next_input.cols(), rng);  // first: the order of the draws fixes the run
  n.cur = noise(b.input.cols(), rng);
  return n;
}

SacStats Sac::update(const SacBatch& b, const SacNoise& drawn) {
  SacStats st;
  const float alpha = this->alpha();
  const Matrix &next_eps = drawn.next, &eps = drawn.cur;
  if (next_eps.cols() != b.next_input.cols() || eps.cols() != b.input.cols() || eps.rows() != action_dim_ || next_eps.rows() != action_dim_)
    throw std::invalid_argument("Sac::update: noise drawn for another batch size than the batch's");

  // Two lanes: the actor's passes at t + 1 and at t (the actor changes only at the end), then one lane per twin
  // critic. Every quantity is the one the serial order computes: the critics' step comes before the actor's.
  Sample next, cur;
  inTwoLanes(twoLanes(), [&] { next = sampleWithNoise(b.next_input, next_eps, next_cache_); },
             [&] { cur = sampleWithNoise(b.input, eps, actor_cache_); });

  // Critic target: r + gamma (1 - term) (min Q_targ(s', a') - alpha log pi(a'|s')); an m-step return has its
  // discounted reward sum in r, the state m steps on in s' and gamma^m in b.discount.
  const Matrix xn = criticInput(b.next_input, next.action);
  Eigen::RowVectorXf tq1, tq2;
  inTwoLanes(twoLanes(), [&] { tq1 = targets_[0].forward(xn); }, [&] { tq2 = targets_[1].forward(xn); });
  const Eigen::ArrayXf soft = tq1.array().min(tq2.array()).transpose() - alpha * next.log_prob.array();
  Eigen::ArrayXf disc = Eigen::ArrayXf::Constant(b.reward.size(), config_.gamma);
  if (b.discount.size() == b.reward.size()) disc = b.discount.array();
  Eigen::RowVectorXf y = (b.reward.array() + disc * (1.0f - b.terminal.array()) * soft).transpose();
  if (b.target_max.size() == y.size()) y = y.cwiseMin(b.target_max.transpose());

  const Matrix x = criticInput(b.input, b.action);
  float loss[2] = {0, 0};
  auto criticStep = [&](int i) {
    loss[i] = criticLoss(i, x, y, true, i == 0 ? &st.q_mean : nullptr);
    critic_opt_[i].step(critics_[i]);
    targets_[i].polyak(critics_[i], config_.tau);  // target i is not read again in this update
  };
  inTwoLanes(twoLanes(), [&] { criticStep(0); }, [&] { criticStep(1); });
  st.critic_loss = loss[0] + loss[1];

  // Actor: minimise mean(alpha log pi - min Q) through the reparameterised sample.
  st.actor_loss = actorStep(cur, b.input, true);
  actor_opt_.step(actor_);

  // Temperature: d/dlog_alpha of -alpha (log pi + target_entropy).
  st.entropy = -cur.log_prob.mean();
  if (config_.auto_alpha) {
    const float grad = -alpha * (cur.log_prob.array() + target_entropy_).mean();
    log_alpha_ = alpha_opt_.step(log_alpha_, grad);
  }
  st.alpha = this->alpha();
  return st;
}

void Sac::save(std::ostream& os) const {
  actor_.save(os);
  for (int i = 0; i < 2; ++i) {
    critics_[i].save(os);
    targets_[i].save(os);
  }
  actor_opt_.save(os);
  for (const auto& o : critic_opt_) o.save(os);
  os.write(reinterpret_cast<const char*>(&log_alpha_), sizeof log_alpha_);
  // the temperature's Adam field by field, in the layout of the struct on x86-64 (three floats, four zero
  // bytes, a 64-bit step count), so that no uninitialised padding reaches the file
  const float f[4] = {alpha_opt_.lr, alpha_opt_.m, alpha_opt_.v, 0.f};
  const std::int64_t t = alpha_opt_.t;
  os.write(reinterpret_cast<const char*>(f), sizeof f);
  os.write(reinterpret_cast<const char*>(&t), sizeof t);
}

void Sac::save(StateWriter& w) const {
  w.pod(static_cast<std::int32_t>(input_dim_));
  w.pod(static_cast<std::int32_t>(action_dim_));
  actor_.save(w);
  for (int i = 0; i < 2; ++i) {
    critics_[i].save(w);
    targets_[i].save(w);
  }
  actor_opt_.save(w);
  for (const auto& o : critic_opt_) o.save(w);
  w.pod(log_alpha_);
  w.pod(alpha_opt_.lr);
  w.pod(alpha_opt_.m);
  w.pod(alpha_opt_.v);
  w.pod(static_cast<std::int64_t>(alpha_opt_.t));
}

void Sac::load(StateReader& r) {
  const auto in = r.pod<std::int32_t>("input size"), act = r.pod<std::int32_t>("action size");
  if (in != input_dim_ || act != action_dim_)
    r.fail("networks of input " + std::to_string(in) + " and action " + std::to_string(act) + ", the run's configuration builds " +
           std::to_string(input_dim_) + " and " + std::to_string(action_dim_) + ": a checkpoint of another agent or environment?");
  actor_.load(r, "actor");
  for (int i = 0; i < 2; ++i) {
    critics_[i].load(r, "critic " + std::to_string(i));
    targets_[i].load(r, "target critic " + std::to_string(i));
  }
  actor_opt_.load(r, "actor optimiser");
  for (int i = 0; i < 2; ++i) critic_opt_[i].load(r, "critic " + std::to_string(i) + " optimiser");
  log_alpha_ = r.pod<float>("temperature");
  alpha_opt_.lr = r.pod<float>("temperature optimiser");
  alpha_opt_.m = r.pod<float>("temperature optimiser");
  alpha_opt_.v = r.pod<float>("temperature optimiser");
  alpha_opt_.t = static_cast<long>(r.pod<std::int64_t>("temperature optimiser"));
  if (!std::isfinite(log_alpha_)) r.fail("the temperature is not finite");
}

void Sac::load(std::istream& is) {
  actor_.load(is);
  for (int i = 0; i < 2; ++i) {
    critics_[i].load(is);
    targets_[i].load(is);
  }
  actor_opt_.load(is);
  for (auto& o : critic_opt_) o.load(is);
  is.read(reinterpret_cast<char*>(&log_alpha_), sizeof log_alpha_);
  float f[4];
  std::int64_t t = 0;
  is.read(reinterpret_cast<char*>(f), sizeof f);
  is.read(reinterpret_cast<char*>(&t), sizeof t);
  alpha_opt_.lr = f[0];
  alpha_opt_.m = f[1];
  alpha_opt_.v = f[2];
  alpha_opt_.t = static_cast<long>(t);
  if (!is) throw UsageError("checkpoint is truncated");
}

}  // namespace gcp::core
