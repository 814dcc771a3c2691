// gcp_bench: simulator steps per second of every environment, SAC gradient updates per second and
// whole-loop training steps per second, as a table.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <unistd.h>

#include "cli.h"
#include "gcp_core/env/registry.h"
#include "gcp_core/train/trainer.h"
#include "gcp_core/util/allocator.h"

namespace {
using namespace gcp;
using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point a) { return std::chrono::duration<double>(Clock::now() - a).count(); }

/// Updates/s of Sac::update on random batches of the given shape.
double updatesPerSecond(int input_dim, int action_dim, const std::vector<int>& hidden, int batch, int threads, int updates) {
  Eigen::setNbThreads(threads);
  core::Rng rng(1);
  core::SacConfig cfg;
  cfg.hidden = hidden;
  cfg.batch_size = batch;
  core::Sac sac(input_dim, action_dim, cfg, rng);
  core::SacBatch b;
  b.input = core::Matrix::Random(input_dim, batch);
  b.next_input = core::Matrix::Random(input_dim, batch);
  b.action = core::Matrix::Random(action_dim, batch);
  b.reward = (core::Vector::Random(batch).array() > 0).cast<float>();
  b.terminal = b.reward;
  for (int i = 0; i < 5; ++i) sac.update(b, rng);  // warm-up
  const auto t0 = Clock::now();
  for (int i = 0; i < updates; ++i) sac.update(b, rng);
  return updates / seconds(t0);
}

/// Environment steps/s of the simulator alone: uniform random actions, a new training episode whenever one ends.
double simStepsPerSecond(const std::string& name, long steps) {
  auto env = core::makeEnv(core::loadEnvConfig(name));
  core::Rng rng(3);
  core::Vector a(env->actionDim());
  env->reset(rng);
  const auto t0 = Clock::now();
  for (long i = 0; i < steps; ++i) {
    for (Eigen::Index k = 0; k < a.size(); ++k) a[k] = static_cast<float>(rng.uniform(-1, 1));
    const core::StepResult r = env->step(a);
    if (r.terminal || r.truncated) env->reset(rng);
  }
  return steps / seconds(t0);
}

std::string shape(const std::vector<int>& hidden) {
  std::string s = "[";
  for (std::size_t i = 0; i < hidden.size(); ++i) s += (i ? "," : "") + std::to_string(hidden[i]);
  return s + "]";
}

/// Seconds of one whole gcp_train run (acting, replay with HER, one update per step, evaluations).
double trainSeconds(const std::string& env, const std::string& agent, long steps, long random_steps, int threads) {
  YAML::Node over;
  over["steps"] = steps;
  over["random_steps"] = random_steps;
  over["eval_every"] = steps;
  over["threads"] = threads;
  over["progress_seconds"] = 86400;  // no progress line within a benchmark run (the largest period allowed)
  const auto cfg = core::TrainConfig::resolve(env, agent, over);
  core::Trainer t(cfg);
  const auto dir = std::filesystem::temp_directory_path() / ("gcp_bench_" + std::to_string(::getpid()));
  std::ostringstream sink;
  const auto t0 = Clock::now();
  t.run(dir.string(), sink);
  const double s = seconds(t0);
  std::filesystem::remove_all(dir);
  return s;
}

/// Training steps/s of the learning phase (one update per step): the difference of a short and a long
/// run with the same random warm-up, so start-up, warm-up and the evaluations cancel out.
double trainStepsPerSecond(const std::string& env, const std::string& agent, long steps, int threads) {
  const long warm = 300;
  const double t_short = trainSeconds(env, agent, warm + steps / 5, warm, threads);
  const double t_long = trainSeconds(env, agent, warm + steps, warm, threads);
  return (steps - steps / 5) / (t_long - t_short);
}
}  // namespace

int main(int argc, char** argv) {
  gcp::core::keepLargeAllocationsOnTheHeap();
  return agent::runTool("gcp_bench", [&] {
    const agent::Args args(argc, argv,
                           {{"updates", "timed SAC updates per row (default 300)"},
                            {"steps", "learning-phase steps of the training rows (default 3000)"},
                            {"env", "environment of the training rows (default dubins_hallway)"},
                            {"sim-steps", "random-action steps timed per environment in the simulator rows (default 20000)"}},
                           "usage: gcp_bench [--updates N] [--steps N] [--env NAME] [--sim-steps N]");
    if (args.help()) {
      std::cout << args.usage();
      return 0;
    }
    const int updates = static_cast<int>(args.getLong("updates", 300));
    const long steps = args.getLong("steps", 3000);
    const std::string env = args.get("env", "dubins_hallway");
    const long sim_steps = args.getLong("sim-steps", 20000);
    if (updates < 1 || steps < 500 || sim_steps < 1) throw core::UsageError("--updates and --sim-steps must be >= 1 and --steps >= 500");
    const auto train_cfg = core::TrainConfig::resolve(env, "gcp2", YAML::Node());
    std::printf("| benchmark | shape | threads | rate |\n|---|---|---|---|\n");
    for (const auto& name : core::environmentNames()) {
      const double r = simStepsPerSecond(name, sim_steps);
      std::printf("| simulator alone, %s, random actions | - | 1 | %.0f steps/s |\n", name.c_str(), r);
      std::fflush(stdout);
    }
    for (int threads : {1, 2}) {
      const double u = updatesPerSecond(12, 1, {256, 256}, 256, threads, updates);
      std::printf("| SAC update (gcp2 input 12, action 1) | [256,256] batch 256 | %d | %.1f updates/s |\n", threads, u);
      std::fflush(stdout);
    }
    for (int threads : {1, 2}) {
      const double u = updatesPerSecond(12, 1, {512, 512}, 256, threads, std::max(1, updates / 3));
      std::printf("| SAC update (gcp2 input 12, action 1) | [512,512] batch 256 | %d | %.1f updates/s |\n", threads, u);
      std::fflush(stdout);
    }
    for (int threads : {1, 2}) {
      const double s = trainStepsPerSecond(env, "gcp2", steps, threads);
      std::printf("| gcp_train learning phase, %s gcp2, 1 update/step | %s batch %d | %d | %.1f steps/s |\n", env.c_str(),
                  shape(train_cfg.sac.hidden).c_str(), train_cfg.sac.batch_size, threads, s);
      std::fflush(stdout);
    }
    return 0;
  });
}
