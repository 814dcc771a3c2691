// gcp_bench: the in-process rows of scripts/bench, as markdown table rows. Each figure is measured --repeat times
// (min / median / max). Rows: the simulator alone; SAC updates of every environment's network with their
// matrix-product FLOPs beside Eigen's products of the same shapes timed in this process; HER batch sampling with its
// planner calls; the learning phase of gcp_train (one update per step). `--rss ENV` instead fills a replay buffer of
// 1M transitions and prints its memory against the bytes it stores (one process per environment: peak RSS is the
// process's).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <malloc.h>
#include <sstream>
#include <unistd.h>

#include "cli.h"
#include "gcp_core/env/registry.h"
#include "gcp_core/train/trainer.h"
#include "gcp_core/util/allocator.h"
#include "gcp_core/util/lanes.h"

namespace {
using namespace gcp;
using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point a) { return std::chrono::duration<double>(Clock::now() - a).count(); }

struct Stats {
  double min = 0, median = 0, max = 0;
};

/// `repeat` measurements of `rate` (each a rate per second), summarised.
Stats measure(int repeat, const std::function<double()>& rate) {
  std::vector<double> v;
  for (int i = 0; i < repeat; ++i) v.push_back(rate());
  std::sort(v.begin(), v.end());
  return {v.front(), v[v.size() / 2], v.back()};
}

/// Calls of `f` per second over at least `budget` seconds (after one untimed call).
double callsPerSecond(double budget, const std::function<void()>& f) {
  f();
  long n = 0;
  const auto t0 = Clock::now();
  do {
    f();
    ++n;
  } while (seconds(t0) < budget);
  return n / seconds(t0);
}

void row(const std::string& what, const std::string& shape, int threads, const Stats& s, const char* unit, const std::string& note,
         const char* fmt = "%.1f") {
  auto f = [&](double x) {
    char b[64];
    std::snprintf(b, sizeof b, fmt, x);
    return std::string(b);
  };
  std::printf("| %s | %s | %d | %s | %s | %s | %s | %s |\n", what.c_str(), shape.c_str(), threads, f(s.min).c_str(), f(s.median).c_str(),
              f(s.max).c_str(), unit, note.c_str());
  std::fflush(stdout);
}

std::string shapeOf(const std::vector<int>& hidden) {
  std::string s = "[";
  for (std::size_t i = 0; i < hidden.size(); ++i) s += (i ? "," : "") + std::to_string(hidden[i]);
  return s + "]";
}

/// One matrix product of an update: C (m x n) = A (m x k) B (k x n), A or B read transposed.
struct Product {
  int m, n, k;
  bool trans_a, trans_b;
};

/// The products of one Sac::update (sac.cpp) for networks of these layer sizes, batch b: the actor forward at t and
/// t+1; both target critics forward; each critic forward, weight gradients and the gradients passed down (not into
/// the input); each critic forward and backward to the action for the actor; the actor's weight gradients and the
/// gradients passed down.
std::vector<Product> updateProducts(int input, int action, const std::vector<int>& hidden, int b) {
  auto sizes = [&](int in, int out) {
    std::vector<int> s{in};
    s.insert(s.end(), hidden.begin(), hidden.end());
    s.push_back(out);
    return s;
  };
  const auto actor = sizes(input, 2 * action), critic = sizes(input + action, 1);
  std::vector<Product> p;
  auto forward = [&](const std::vector<int>& s) {
    for (std::size_t l = 0; l + 1 < s.size(); ++l) p.push_back({s[l + 1], b, s[l], false, false});
  };
  auto backward = [&](const std::vector<int>& s, bool weights, bool into_input) {
    for (std::size_t l = s.size() - 1; l-- > 0;) {
      if (weights) p.push_back({s[l + 1], s[l], b, false, true});
      if (l > 0 || into_input) p.push_back({s[l], b, s[l + 1], true, false});
    }
  };
  for (int i = 0; i < 2; ++i) forward(actor);
  for (int i = 0; i < 2; ++i) forward(critic);
  for (int i = 0; i < 2; ++i) {
    forward(critic);
    backward(critic, true, false);
  }
  for (int i = 0; i < 2; ++i) {
    forward(critic);
    backward(critic, false, true);
  }
  backward(actor, true, false);
  return p;
}

double flopsOf(const std::vector<Product>& ps) {
  double f = 0;
  for (const auto& p : ps) f += 2.0 * p.m * p.n * p.k;
  return f;
}

/// Lists of products per second (each product as Mlp computes it) with Eigen on `threads` threads, each product
/// split by Eigen; or, with `lanes`, half of the products (alternate ones) on each of two threads, each product
/// single-threaded: the two ways two cores can run the same products.
double productListsPerSecond(const std::vector<Product>& ps, int threads, double budget, bool lanes = false) {
  Eigen::setNbThreads(threads);
  std::vector<core::Matrix> a, b, c;
  for (const auto& p : ps) {
    a.push_back(core::Matrix::Random(p.trans_a ? p.k : p.m, p.trans_a ? p.m : p.k));
    b.push_back(core::Matrix::Random(p.trans_b ? p.n : p.k, p.trans_b ? p.k : p.n));
    c.push_back(core::Matrix::Zero(p.m, p.n));
  }
  auto products = [&](std::size_t first, std::size_t stride) {
    for (std::size_t i = first; i < ps.size(); i += stride) {
      if (ps[i].trans_a) c[i].noalias() = a[i].transpose() * b[i];
      else if (ps[i].trans_b) c[i].noalias() += a[i] * b[i].transpose();
      else c[i].noalias() = a[i] * b[i];
    }
  };
  if (!lanes) return callsPerSecond(budget, [&] { products(0, 1); });
  return callsPerSecond(budget, [&] { core::inTwoLanes(true, [&] { products(0, 2); }, [&] { products(1, 2); }); });
}

/// Sac::update calls per second on a random batch of the given shape.
double updatesPerSecond(int input, int action, const std::vector<int>& hidden, int batch, int threads, double budget) {
  Eigen::setNbThreads(threads);
  core::Rng rng(1);
  core::SacConfig cfg;
  cfg.hidden = hidden;
  cfg.batch_size = batch;
  core::Sac sac(input, action, cfg, rng);
  core::SacBatch b;
  b.input = core::Matrix::Random(input, batch);
  b.next_input = core::Matrix::Random(input, batch);
  b.action = core::Matrix::Random(action, batch);
  b.reward = (core::Vector::Random(batch).array() > 0).cast<float>();
  b.terminal = b.reward;
  for (int i = 0; i < 3; ++i) sac.update(b, rng);  // warm-up
  return callsPerSecond(budget, [&] { sac.update(b, rng); });
}

/// Environment steps/s of the simulator alone: uniform random actions, a new training episode whenever one ends.
double simStepsPerSecond(const std::string& name, double budget) {
  auto env = core::makeEnv(core::loadEnvConfig(name));
  core::Rng rng(3);
  core::Vector a(env->actionDim());
  env->reset(rng);
  long steps = 0;
  const auto t0 = Clock::now();
  while (seconds(t0) < budget)
    for (int i = 0; i < 100; ++i, ++steps) {
      for (Eigen::Index k = 0; k < a.size(); ++k) a[k] = static_cast<float>(rng.uniform(-1, 1));
      const core::StepResult r = env->step(a);
      if (r.terminal || r.truncated) env->reset(rng);
    }
  return steps / seconds(t0);
}

/// A gcp2 run of `steps` steps of which `random` are random, in a temporary folder; then `after` on its trainer.
void trainRun(const std::string& env, long steps, long random, const std::function<void(core::Trainer&)>& after) {
  YAML::Node over;
  over["steps"] = steps;
  over["random_steps"] = random;
  over["eval_every"] = steps;
  over["eval_episodes"] = 1;
  over["progress_seconds"] = 86400;  // no progress line within a benchmark run (the largest period allowed)
  core::Trainer t(core::TrainConfig::resolve(env, "gcp2", over));
  const auto dir = std::filesystem::temp_directory_path() / ("gcp_bench_" + std::to_string(::getpid()));
  std::ostringstream sink;
  t.run(dir.string(), sink);
  after(t);
  std::filesystem::remove_all(dir);
}

/// Milliseconds per batch of 256 sampled from the buffer of a run of `fill` random steps, measured `repeat` times on
/// that one buffer; `queries`: planner calls per batch (bg' recomputed), over all of them.
Stats herBatchMs(const std::string& env, long fill, int repeat, double budget, double* queries) {
  Stats s;
  trainRun(env, fill, fill, [&](core::Trainer& t) {
    core::Rng rng(5);
    long q = 0, n = 0;
    s = measure(repeat, [&] {
      return 1000.0 / callsPerSecond(budget, [&] {
        core::SampledGoals sg;
        t.buffer().sample(256, t.inputs(), rng, &sg);
        q += sg.planner_queries;
        ++n;
      });
    });
    *queries = static_cast<double>(q) / n;
  });
  return s;
}

/// A field of /proc/self/status in kB (VmRSS: resident now, VmHWM: the peak).
long procStatusKb(const std::string& field) {
  std::ifstream in("/proc/self/status");
  for (std::string line; std::getline(in, line);)
    if (line.rfind(field + ":", 0) == 0) return std::stol(line.substr(field.size() + 1));
  return -1;
}

/// Heap bytes the process has allocated and not freed (glibc's arena and mmap blocks).
double heapInUse() {
  const struct mallinfo2 m = mallinfo2();
  return static_cast<double>(m.uordblks + m.hblkhd);
}

/// Bytes of the matrices of every episode in `buffer` (states, achieved goals, actions, sub-step paths, goals).
double storedBytes(const core::EpisodeBuffer& buffer) {
  double floats = 0;
  for (std::size_t i = 0; i < buffer.episodes(); ++i) {
    const core::EpisodeView e = buffer.episode(i);
    floats += static_cast<double>(e.obs.size() + e.ag.size() + e.actions.size() + e.paths.size() + e.bg.size() + e.fg.size());
  }
  return 4 * floats;
}

/// Replay memory of `capacity` transitions of `env`: episodes of a random run copied into a buffer until it is full
/// (the heap it takes against the bytes of its matrices), then as many again and half as many more, the oldest
/// dropped (the process's resident memory after each: flat once the buffer is full).
void rssRow(const std::string& env, long capacity) {
  trainRun(env, 20000, 20000, [&](core::Trainer& t) {
    core::EpisodeBuffer buffer(capacity, t.evalEnv(), t.planner(), t.spec(), t.config().her);
    const double heap0 = heapInUse();
    auto fill = [&](long n) {
      for (long added = 0; added < n;)
        for (std::size_t i = 0; i < t.buffer().episodes() && added < n; ++i) {
          added += t.buffer().episode(i).length();
          buffer.add(t.buffer().episode(i).copy());
        }
    };
    fill(capacity);
    const double heap_full = heapInUse() - heap0, bytes = storedBytes(buffer);
    fill(capacity);  // every stored episode replaced once: the block has been written end to end
    const long rss_turned = procStatusKb("VmRSS");
    fill(capacity / 2);
    const double heap_after = heapInUse() - heap0, mib = 1.0 / (1 << 20);
    char note[320];
    std::snprintf(note, sizeof note,
                  "%ld episodes; their matrices %.0f MiB, the heap they take %.2fx that; process RSS %.0f MiB after %ld more "
                  "transitions, %.0f MiB after %ld more",
                  static_cast<long>(buffer.episodes()), bytes * mib, heap_full / bytes, rss_turned / 1024.0, capacity,
                  procStatusKb("VmRSS") / 1024.0, capacity + capacity / 2);
    row("replay memory, " + env + ", " + std::to_string(capacity) + " transitions", "-", 1, {heap_full * mib, heap_full * mib, heap_after * mib},
        "MiB", note, "%.0f");
  });
}

/// The update rows of one environment's network on 1 and 2 threads, with the FLOPs of its products and Eigen's
/// rate on the same products.
void updateRows(const std::string& env, int repeat, double budget) {
  core::Trainer t(core::TrainConfig::resolve(env, "gcp2", YAML::Node()));
  const auto& sac = t.config().sac;
  const int input = t.inputs().dim(), action = t.evalEnv().actionDim(), batch = sac.batch_size;
  const auto products = updateProducts(input, action, sac.hidden, batch);
  const double gflop = flopsOf(products) / 1e9;
  const std::string shape = shapeOf(sac.hidden) + " in " + std::to_string(input) + " act " + std::to_string(action) + " batch " +
                            std::to_string(batch);
  for (int threads : {1, 2}) {
    const Stats u = measure(repeat, [&] { return updatesPerSecond(input, action, sac.hidden, batch, threads, budget); });
    const Stats g = measure(repeat, [&] { return productListsPerSecond(products, threads, budget) * gflop; });
    // on two threads the GEMM figure is the better of Eigen splitting each product and two lanes of whole products
    const double lanes = threads > 1 ? measure(repeat, [&] { return productListsPerSecond(products, threads, budget, true) * gflop; }).median : 0;
    const double gemm = std::max(g.median, lanes);
    char note[240];
    std::snprintf(note, sizeof note, "%.3f GFLOP/update: %.0f GFLOP/s; its products alone %.0f GFLOP/s (Eigen split %.0f%s); ratio %.2f",
                  gflop, u.median * gflop, gemm, g.median, threads > 1 ? (", two lanes " + std::to_string(static_cast<int>(lanes + 0.5))).c_str() : "",
                  u.median * gflop / gemm);
    row("SAC update, " + env, shape, threads, u, "updates/s", note);
  }
}
}  // namespace

int main(int argc, char** argv) {
  gcp::core::keepLargeAllocationsOnTheHeap();
  return agent::runTool("gcp_bench", [&] {
    const agent::Args args(argc, argv,
                           {{"repeat", "measurements per row, summarised as min / median / max (default 5)"},
                            {"seconds", "seconds per measurement of the rate rows (default 1)"},
                            {"env", "only this environment (default: all)"},
                            {"rss", "ENV: instead, the replay memory row of ENV at 1M transitions"}},
                           "usage: gcp_bench [--repeat N] [--seconds S] [--env NAME] | --rss ENV\n"
                           "(the learning phase of whole runs at two revisions: scripts/bench)");
    if (args.help()) {
      std::cout << args.usage();
      return 0;
    }
    if (args.has("rss")) {
      rssRow(args.get("rss"), 1000000);
      return 0;
    }
    const int repeat = static_cast<int>(args.getLong("repeat", 5));
    const double budget = std::stod(args.get("seconds", "1"));
    if (repeat < 1 || !(budget > 0)) throw core::UsageError("--repeat must be >= 1 and --seconds > 0");
    std::vector<std::string> envs = core::environmentNames();
    if (args.has("env")) envs = {args.get("env")};
    std::printf("| benchmark | shape | threads | min | median | max | unit | note |\n|---|---|---|---|---|---|---|---|\n");
    for (const auto& e : envs) row("simulator alone, " + e + ", random actions", "-", 1, measure(repeat, [&] { return simStepsPerSecond(e, budget); }), "steps/s", "", "%.0f");
    for (const auto& e : envs) updateRows(e, repeat, budget);
    for (const auto& e : envs) {
      double q = 0;
      const Stats s = herBatchMs(e, 5000, repeat, budget, &q);
      row("HER batch of 256 with its planner calls, " + e, "5000 stored steps", 1, s, "ms/batch", std::to_string(static_cast<int>(q + 0.5)) + " planner queries per batch", "%.3f");
    }
    return 0;
  });
}
