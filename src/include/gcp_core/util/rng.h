#pragma once
#include <cmath>
#include <cstdint>

#include "gcp_core/util/state_file.h"

namespace gcp::core {

/// Seeded pseudo-random source (xoshiro256**); portable, so a seed gives the same run everywhere.
class Rng {
 public:
  explicit Rng(std::uint64_t seed = 0) { reseed(seed); }

  /// Restart the stream from a seed (expanded with splitmix64).
  void reseed(std::uint64_t seed) {
    std::uint64_t z = seed;
    for (auto& s : s_) {
      z += 0x9e3779b97f4a7c15ULL;
      std::uint64_t x = z;
      x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
      x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
      s = x ^ (x >> 31);
    }
    has_spare_ = false;
  }

  /// Next raw 64-bit value.
  std::uint64_t next() {
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }

  /// Uniform double in [0, 1).
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  /// Uniform double in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Uniform integer in [lo, hi] (inclusive).
  long uniformInt(long lo, long hi) {
    const auto span = static_cast<std::uint64_t>(hi - lo + 1);
    return lo + static_cast<long>(next() % span);
  }
  /// Standard normal sample (Box-Muller with a cached spare).
  double normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    double u1 = uniform();
    while (u1 <= 1e-300) u1 = uniform();
    const double u2 = uniform();
    const double r = std::sqrt(-2.0 * std::log(u1));
    spare_ = r * std::sin(2.0 * M_PI * u2);
    has_spare_ = true;
    return r * std::cos(2.0 * M_PI * u2);
  }
  /// True with probability p.
  bool bernoulli(double p) { return uniform() < p; }

  /// The whole state (the four words and the cached normal), for checkpoints that resume a run exactly.
  void save(StateWriter& w) const {
    for (auto s : s_) w.pod(s);
    w.pod(spare_);
    w.pod(static_cast<std::uint8_t>(has_spare_));
  }
  void load(StateReader& r) {
    for (auto& s : s_) s = r.pod<std::uint64_t>("random stream");
    spare_ = r.pod<double>("random stream");
    has_spare_ = r.pod<std::uint8_t>("random stream") != 0;
  }
  /// The state as bytes (save's layout), to hand a stream to another process; setBytes throws StateFileError,
  /// naming `origin`, unless the bytes are exactly one stream.
  std::string bytes() const {
    StateWriter w;
    save(w);
    return w.data();
  }
  void setBytes(std::string bytes, const std::string& origin) {
    StateReader r(std::move(bytes), origin);
    load(r);
    r.expectEnd();
  }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t s_[4]{};
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace gcp::core
