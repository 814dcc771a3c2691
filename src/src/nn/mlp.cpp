#include "gcp_core/nn/mlp.h"

#include "gcp_core/util/lanes.h"

#include <algorithm>
#include <cmath>
#include <istream>
#include <ostream>

namespace gcp::core {
namespace {

void writeMatrix(std::ostream& os, const Matrix& m) {
  const std::int64_t r = m.rows(), c = m.cols();
  os.write(reinterpret_cast<const char*>(&r), sizeof r);
  os.write(reinterpret_cast<const char*>(&c), sizeof c);
  os.write(reinterpret_cast<const char*>(m.data()), static_cast<std::streamsize>(sizeof(float) * r * c));
}

void readMatrix(std::istream& is, Matrix& m) {
  std::int64_t r = 0, c = 0;
  is.read(reinterpret_cast<char*>(&r), sizeof r);
  is.read(reinterpret_cast<char*>(&c), sizeof c);
  if (!is || r < 0 || c < 0 || r > (1 << 20) || c > (1 << 20)) throw UsageError("checkpoint is truncated or corrupt");
  if (m.size() != 0 && (m.rows() != r || m.cols() != c))
    throw UsageError("checkpoint layer shape " + std::to_string(r) + "x" + std::to_string(c) + " does not match the configured " +
                     std::to_string(m.rows()) + "x" + std::to_string(m.cols()));
  m.resize(r, c);
  is.read(reinterpret_cast<char*>(m.data()), static_cast<std::streamsize>(sizeof(float) * r * c));
  if (!is) throw UsageError("checkpoint is truncated");
}

void writeVector(std::ostream& os, const Vector& v) { writeMatrix(os, Matrix(v)); }
void readVector(std::istream& is, Vector& v) {
  Matrix m(v.size(), v.size() ? 1 : 0);
  readMatrix(is, m);
  v = m.col(0);
}

}  // namespace

Mlp::Mlp(int in, const std::vector<int>& hidden, int out, Rng& rng) {
  std::vector<int> sizes{in};
  sizes.insert(sizes.end(), hidden.begin(), hidden.end());
  sizes.push_back(out);
  for (std::size_t i = 0; i + 1 < sizes.size(); ++i) {
    Linear l;
    const float bound = 1.0f / std::sqrt(static_cast<float>(sizes[i]));
    l.w.resize(sizes[i + 1], sizes[i]);
    l.b.resize(sizes[i + 1]);
    for (Eigen::Index k = 0; k < l.w.size(); ++k) l.w.data()[k] = static_cast<float>(rng.uniform(-bound, bound));
    for (Eigen::Index k = 0; k < l.b.size(); ++k) l.b[k] = static_cast<float>(rng.uniform(-bound, bound));
    l.gw = Matrix::Zero(l.w.rows(), l.w.cols());
    l.gb = Vector::Zero(l.b.size());
    layers_.push_back(std::move(l));
  }
}

const Matrix& Mlp::forward(const Matrix& x, MlpCache& c) const {
  c.acts.resize(layers_.size() + 1);
  c.acts[0] = x;
  for (std::size_t i = 0; i < layers_.size(); ++i) {
    Matrix& y = c.acts[i + 1];
    y.resize(layers_[i].w.rows(), x.cols());
    y.noalias() = layers_[i].w * c.acts[i];
    y.colwise() += layers_[i].b;
    if (i + 1 < layers_.size()) y = y.cwiseMax(0.0f);
  }
  return c.acts.back();
}

void Mlp::backward(const Matrix& dout, Matrix* dx, bool accumulate, MlpCache& c) {
  c.delta = dout;
  for (std::size_t i = layers_.size(); i-- > 0;) {
    Linear& l = layers_[i];
    const bool down = i > 0 || dx != nullptr;
    // the layer's weight gradient and the gradient it passes down read the same delta: two lanes
    inTwoLanes(
        accumulate && down && twoLanes(),
        [&] {
          if (!accumulate) return;
          l.gw.noalias() += c.delta * c.acts[i].transpose();
          l.gb += c.delta.rowwise().sum();
        },
        [&] {
          if (!down) return;
          c.delta_next.resize(l.w.cols(), c.delta.cols());
          c.delta_next.noalias() = l.w.transpose() * c.delta;
          if (i > 0) c.delta_next = (c.acts[i].array() > 0.0f).select(c.delta_next, 0.0f);
        });
    if (!down) break;
    std::swap(c.delta, c.delta_next);
  }
  if (dx != nullptr) *dx = c.delta;
}

void Mlp::zeroGrad() {
  for (auto& l : layers_) {
    l.gw.setZero();
    l.gb.setZero();
  }
}

void Mlp::polyak(const Mlp& other, float tau) {
  for (std::size_t i = 0; i < layers_.size(); ++i) {
    layers_[i].w = tau * other.layers_[i].w + (1.0f - tau) * layers_[i].w;
    layers_[i].b = tau * other.layers_[i].b + (1.0f - tau) * layers_[i].b;
  }
}

void Mlp::save(std::ostream& os) const {
  const std::int64_t n = static_cast<std::int64_t>(layers_.size());
  os.write(reinterpret_cast<const char*>(&n), sizeof n);
  for (const auto& l : layers_) {
    writeMatrix(os, l.w);
    writeVector(os, l.b);
  }
}

void Mlp::save(StateWriter& w) const {
  w.pod(static_cast<std::int64_t>(layers_.size()));
  for (const auto& l : layers_) {
    w.matrix(l.w);
    w.vector(l.b);
  }
}

void Mlp::load(StateReader& r, const std::string& name) {
  const auto n = r.pod<std::int64_t>(name + " layer count");
  if (n != static_cast<std::int64_t>(layers_.size()))
    r.fail(name + " has " + std::to_string(n) + " layers, the run's configuration builds " + std::to_string(layers_.size()));
  for (std::size_t i = 0; i < layers_.size(); ++i) {
    r.matrixInto(layers_[i].w, name + " layer " + std::to_string(i) + " weights");
    r.vectorInto(layers_[i].b, name + " layer " + std::to_string(i) + " biases");
  }
}

void Mlp::load(std::istream& is) {
  std::int64_t n = 0;
  is.read(reinterpret_cast<char*>(&n), sizeof n);
  if (!is || n != static_cast<std::int64_t>(layers_.size()))
    throw UsageError("checkpoint has " + std::to_string(n) + " layers, the configured network has " + std::to_string(layers_.size()));
  for (auto& l : layers_) {
    readMatrix(is, l.w);
    readVector(is, l.b);
  }
}

Adam::Adam(const Mlp& net, float lr, float beta1, float beta2, float eps) : lr_(lr), beta1_(beta1), beta2_(beta2), eps_(eps) {
  for (const auto& l : net.layers()) {
    mw_.push_back(Matrix::Zero(l.w.rows(), l.w.cols()));
    vw_.push_back(Matrix::Zero(l.w.rows(), l.w.cols()));
    mb_.push_back(Vector::Zero(l.b.size()));
    vb_.push_back(Vector::Zero(l.b.size()));
  }
}

namespace {
using Flat = Eigen::Map<Eigen::ArrayXf>;
using ConstFlat = Eigen::Map<const Eigen::ArrayXf>;

/// Adam on elements [from, to) of one parameter array: the three passes of the textbook update, over a
/// block small enough to stay in cache between them. The same expressions as over the whole array, with block
/// bounds on whole packets, so each element's arithmetic is unchanged.
void adamBlock(float* p, float* m, float* v, const float* g, Eigen::Index from, Eigen::Index to, float beta1, float beta2,
               float step, float eps) {
  constexpr Eigen::Index kBlock = 4096;  // floats: 16 KiB per array
  for (Eigen::Index k = from; k < to; k += kBlock) {
    const Eigen::Index n = std::min(kBlock, to - k);
    Flat mk(m + k, n), vk(v + k, n), pk(p + k, n);
    const ConstFlat gk(g + k, n);
    mk = beta1 * mk + (1.0f - beta1) * gk;
    vk = beta2 * vk + (1.0f - beta2) * gk.square();
    pk -= step * mk / (vk.sqrt() + eps);
  }
}
}  // namespace

void Adam::step(Mlp& net) {
  ++t_;
  const float c1 = 1.0f - std::pow(beta1_, static_cast<float>(t_));
  const float c2 = 1.0f - std::pow(beta2_, static_cast<float>(t_));
  const float step = lr_ * std::sqrt(c2) / c1;
  const float eps = eps_ * std::sqrt(c2);  // same update as lr * mhat / (sqrt(vhat) + eps)
  auto& layers = net.layers();
  // each weight matrix in two halves, split on a 64-byte boundary, one per lane; the biases in the first
  auto half = [&](int lane) {
    for (std::size_t i = 0; i < layers.size(); ++i) {
      Linear& l = layers[i];
      const Eigen::Index size = l.w.size(), mid = (size / 2) & ~Eigen::Index(15);
      adamBlock(l.w.data(), mw_[i].data(), vw_[i].data(), l.gw.data(), lane == 0 ? 0 : mid, lane == 0 ? mid : size, beta1_, beta2_,
                step, eps);
      if (lane == 0)
        adamBlock(l.b.data(), mb_[i].data(), vb_[i].data(), l.gb.data(), 0, l.b.size(), beta1_, beta2_, step, eps);
    }
  };
  inTwoLanes(twoLanes(), [&] { half(0); }, [&] { half(1); });
}

void Adam::save(std::ostream& os) const {
  const std::int64_t t = t_;
  os.write(reinterpret_cast<const char*>(&t), sizeof t);
  for (std::size_t i = 0; i < mw_.size(); ++i) {
    writeMatrix(os, mw_[i]);
    writeMatrix(os, vw_[i]);
    writeVector(os, mb_[i]);
    writeVector(os, vb_[i]);
  }
}

void Adam::save(StateWriter& w) const {
  w.pod(static_cast<std::int64_t>(t_));
  for (std::size_t i = 0; i < mw_.size(); ++i) {
    w.matrix(mw_[i]);
    w.matrix(vw_[i]);
    w.vector(mb_[i]);
    w.vector(vb_[i]);
  }
}

void Adam::load(StateReader& r, const std::string& name) {
  t_ = static_cast<long>(r.count(name + " step count", std::int64_t{1} << 62));
  for (std::size_t i = 0; i < mw_.size(); ++i) {
    const std::string layer = name + " layer " + std::to_string(i);
    r.matrixInto(mw_[i], layer + " weight first moments");
    r.matrixInto(vw_[i], layer + " weight second moments");
    r.vectorInto(mb_[i], layer + " bias first moments");
    r.vectorInto(vb_[i], layer + " bias second moments");
  }
}

void Adam::load(std::istream& is) {
  std::int64_t t = 0;
  is.read(reinterpret_cast<char*>(&t), sizeof t);
  t_ = t;
  for (std::size_t i = 0; i < mw_.size(); ++i) {
    readMatrix(is, mw_[i]);
    readMatrix(is, vw_[i]);
    readVector(is, mb_[i]);
    readVector(is, vb_[i]);
  }
}

float ScalarAdam::step(float param, float grad) {
  ++t;
  m = 0.9f * m + 0.1f * grad;
  v = 0.999f * v + 0.001f * grad * grad;
  const float mhat = m / (1.0f - std::pow(0.9f, static_cast<float>(t)));
  const float vhat = v / (1.0f - std::pow(0.999f, static_cast<float>(t)));
  return param - lr * mhat / (std::sqrt(vhat) + 1e-8f);
}

}  // namespace gcp::core
