#include "gcp_core/train/trainer.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "gcp_core/env/registry.h"

namespace gcp::core {
namespace fs = std::filesystem;
namespace {
std::string num(double v) {
  if (std::isnan(v)) return "nan";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

/// Values separated by spaces, to round-trip precision (one CSV field).
std::string floats(const Vector& v) {
  std::string s;
  char buf[32];
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    std::snprintf(buf, sizeof buf, i == 0 ? "%.9g" : " %.9g", static_cast<double>(v[i]));
    s += buf;
  }
  return s;
}

std::string duration(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  const long t = std::lround(s);
  std::ostringstream o;
  if (t >= 3600) o << t / 3600 << "h";
  if (t >= 60) o << std::setw(t >= 3600 ? 2 : 1) << std::setfill('0') << (t % 3600) / 60 << "m";
  o << std::setw(t >= 60 ? 2 : 1) << std::setfill('0') << t % 60 << "s";
  return o.str();
}

/// Running means of the figures logged to train.csv.
struct Window {
  double ret = 0, success = 0, switches = 0, len = 0;
  int episodes = 0;
  double critic = 0, actor = 0, alpha = 0, entropy = 0, q = 0;
  long sampled = 0, replanned = 0, behind = 0;  ///< HER: transitions, those whose bg' was replanned, of those behind
  int updates = 0;
};
}  // namespace

Trainer::Trainer(TrainConfig config, std::unique_ptr<Planner> planner)
    : config_(std::move(config)), rngs_(config_.seed) {
  Eigen::setNbThreads(config_.threads);
  env_ = makeEnv(config_.env_config);
  eval_env_ = makeEnv(config_.env_config);
  if (!planner) planner = makePlanner(config_.env_config, *env_);
  policy_ = std::make_unique<Policy>(AgentSpec::parse(config_.agent), *env_, std::move(planner), config_.goal_deltas, config_.sac, rngs_.init);
  buffer_ = std::make_unique<EpisodeBuffer>(config_.buffer_capacity, *env_, policy_->planner(), policy_->spec(), config_.her);
}

EvalSummary Trainer::evaluateNow(long step, bool deterministic) {
  Rng rng = RunRngs::eval(config_.seed, step, deterministic);
  return evaluate(*eval_env_, *policy_, eval_env_->evalCases(), episodesPerCase(deterministic), rng, deterministic);
}

void Trainer::run(const std::string& out, std::ostream& log, const RunOptions& options) {
  fs::create_directories(out);
  {
    std::ofstream cfg(fs::path(out) / "config.yaml");
    cfg << config_.toYaml() << "\n";
  }
  std::ofstream train_csv(fs::path(out) / "train.csv"), eval_csv(fs::path(out) / "eval.csv");
  if (!train_csv || !eval_csv) throw UsageError("cannot write CSV files in " + out);
  // her_replanned: share of sampled transitions whose bg' the planner recomputed; her_bg_behind: share of those whose
  // bg' lies behind the agent's motion, more than 120 degrees from it (goalBehind: a goal a car must turn round
  // for); steps_per_s last (wall clock)
  train_csv << "step,episodes,episode_return,success,episode_length,goal_switches,critic_loss,actor_loss,alpha,entropy,q_mean,"
               "her_replanned,her_bg_behind,steps_per_s\n";
  // success_rate (and time to goal, return): the stochastic policy, eval_episodes per case (the paper's
  // protocol); deterministic_success_rate: tanh of the mean, once per case where the environment is deterministic
  eval_csv << "step,success_rate,mean_time_to_goal,mean_return,episodes,deterministic_success_rate\n";
  const std::string ckpt = (fs::path(out) / "checkpoint.bin").string(), best_ckpt = (fs::path(out) / "best.bin").string();
  double best_success = -1;
  std::ofstream transitions;
  if (options.transitions) {
    transitions.open(fs::path(out) / "transitions.csv");
    if (!transitions) throw UsageError("cannot write " + (fs::path(out) / "transitions.csv").string());
    transitions << "step,episode,t,obs,achieved_goal,bg,fg,action,reward,terminal,truncated,next_achieved_goal\n";
  }

  // env_ holds the rules (goal reached, failure) whichever simulator steps
  const Env& env = *env_;
  LocalStepSource local(*env_, rngs_.env);
  StepSource& source = options.source != nullptr ? *options.source : local;
  TrainProgress progress;
  progress.steps = config_.steps;
  EpisodeDriver driver(source, env, policy_->planner(), policy_->spec());
  EpisodeWriter writer;
  Window w;
  double ep_ret = 0;
  bool ep_success = false;
  bool need_reset = true;
  const auto start = std::chrono::steady_clock::now();
  auto last_print = start;
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };

  auto do_eval = [&](long step) {
    const EvalSummary s = evaluateNow(step, false), d = evaluateNow(step, true);
    progress.success_rate = s.success_rate;
    eval_csv << step << "," << num(s.success_rate) << "," << num(s.mean_time_to_goal) << "," << num(s.mean_return) << ","
             << s.episodes << "," << num(d.success_rate) << "\n";
    eval_csv.flush();
    saveCheckpoint(ckpt, policy_->sac(), step);
    if (s.success_rate >= best_success) {  // the latest on ties
      best_success = s.success_rate;
      saveCheckpoint(best_ckpt, policy_->sac(), step);
    }
  };
  do_eval(0);

  long episode = 0;
  for (long step = 0; step < config_.steps; ++step) {
    if (need_reset) {
      driver.reset();
      writer.begin(driver.obs(), driver.achievedGoal(), driver.envGoal());
      ep_ret = 0;
      ep_success = false;
      need_reset = false;
      ++episode;
    }
    const auto [bg, fg] = driver.conditioning();
    const Vector obs = driver.obs(), ag = driver.achievedGoal();  // s_t, as the step moves the driver on
    Vector action(env.actionDim());
    if (step < config_.random_steps) {
      for (Eigen::Index k = 0; k < action.size(); ++k) action[k] = static_cast<float>(rngs_.act.uniform(-1.0, 1.0));
    } else {
      action = policy_->act(obs, ag, bg, fg, false, rngs_.act);
    }
    driver.send(action);

    // the update sees only finished episodes, none of which this step can change
    if (step + 1 > config_.random_steps && buffer_->transitions() > 0) {
      for (int u = 0; u < config_.updates_per_step; ++u) {
        SampledGoals sg;
        const SacBatch b = buffer_->sample(config_.sac.batch_size, policy_->inputs(), rngs_.learn, &sg);
        w.sampled += config_.sac.batch_size;
        w.replanned += sg.planner_queries;
        w.behind += sg.behind;
        const SacStats st = policy_->sac().update(b, rngs_.learn);
        w.critic += st.critic_loss;
        w.actor += st.actor_loss;
        w.alpha += st.alpha;
        w.entropy += st.entropy;
        w.q += st.q_mean;
        ++w.updates;
        progress.last_update = st;
      }
    }

    const StepResult& r = driver.receive(options.observer);
    const Vector& next_ag = driver.achievedGoal();
    if (transitions.is_open()) {
      transitions << step << "," << episode << "," << writer.length() << "," << floats(obs) << "," << floats(ag) << "," << floats(bg) << ","
                  << floats(fg) << "," << floats(action) << "," << floats(Vector::Constant(1, r.reward)) << "," << r.terminal << ","
                  << r.truncated << "," << floats(next_ag) << "\n";
    }
    writer.add(action, bg, fg, r, next_ag);
    ep_ret += r.reward;
    ep_success = ep_success || (r.terminal && !env.failed(r.obs));
    const bool done = driver.ended();
    progress.goal_switches += driver.switched() ? 1 : 0;
    if (done) {
      ++progress.episodes;
      w.switches += driver.tracker().switches();
      w.len += writer.length();
      buffer_->add(writer.finish());
      w.ret += ep_ret;
      w.success += ep_success ? 1 : 0;
      ++w.episodes;
      need_reset = true;
    }

    const long done_steps = step + 1;
    if (done_steps % 1000 == 0) {
      const double e = std::max(1, w.episodes), u = std::max(1, w.updates);
      train_csv << done_steps << "," << w.episodes << "," << num(w.ret / e) << "," << num(w.success / e) << "," << num(w.len / e)
                << "," << num(w.switches / e) << "," << num(w.critic / u) << "," << num(w.actor / u) << "," << num(w.alpha / u)
                << "," << num(w.entropy / u) << "," << num(w.q / u) << "," << num(static_cast<double>(w.replanned) / std::max(1L, w.sampled))
                << "," << num(static_cast<double>(w.behind) / std::max(1L, w.replanned)) << "," << num(done_steps / elapsed()) << "\n";
      train_csv.flush();
      w = Window{};
    }
    if (done_steps % config_.eval_every == 0) do_eval(done_steps);
    progress.step = done_steps;
    progress.steps_per_second = done_steps / elapsed();
    if (options.observer != nullptr) options.observer->onStep(progress);
    const auto now = std::chrono::steady_clock::now();
    if (std::chrono::duration<double>(now - last_print).count() >= config_.progress_seconds || done_steps == config_.steps) {
      last_print = now;
      const double rate = done_steps / elapsed();
      log << "[" << options.log_prefix << "] step " << done_steps << "/" << config_.steps << " (" << std::fixed << std::setprecision(1)
          << 100.0 * done_steps / config_.steps << "%) | " << std::setprecision(0) << rate << " steps/s | ETA "
          << duration((config_.steps - done_steps) / rate) << " | success " << std::setprecision(2) << progress.success_rate
          << std::defaultfloat << std::endl;
    }
  }
  if (config_.steps % config_.eval_every != 0) do_eval(config_.steps);
}

}  // namespace gcp::core
