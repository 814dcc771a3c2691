#include "gcp_core/train/trainer.h"

#include <filesystem>
#include <fstream>

#include "gcp_core/env/registry.h"

namespace gcp::core {
namespace fs = std::filesystem;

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
  std::ofstream(fs::path(out) / "config.yaml") << config_.toYaml() << "\n";
  TrainCsv train_csv(fs::path(out) / "train.csv");
  EvalLog evals(out);
  TransitionsCsv transitions(options.transitions ? fs::path(out) / "transitions.csv" : fs::path());
  ProgressLine line(log, options.log_prefix, config_.progress_seconds, config_.steps);
  LocalStepSource local(*env_, rngs_.env);  // env_ holds the rules (goal reached, failure) whichever simulator steps
  EpisodeDriver driver(options.source != nullptr ? *options.source : local, *env_, policy_->planner(), policy_->spec());
  TrainProgress progress;
  progress.steps = config_.steps;
  auto evaluateAt = [&](long step) { progress.success_rate = evals.record(step, evaluateNow(step, false), evaluateNow(step, true), policy_->sac()); };
  evaluateAt(0);
  EpisodeWriter writer;
  EpisodeTally tally;
  for (long step = 0; step < config_.steps; ++step) {
    if (step == 0 || driver.ended()) tally.start(driver, writer);
    const auto [bg, fg] = driver.conditioning();
    const Vector obs = driver.obs(), ag = driver.achievedGoal();  // s_t, as the step moves the driver on
    const Vector action = step < config_.random_steps ? randomAction() : policy_->act(obs, ag, bg, fg, false, rngs_.act);
    driver.send(action);
    // the update sees only finished episodes, none of which this step can change
    if (step + 1 > config_.random_steps && buffer_->transitions() > 0) learn(train_csv, progress);
    const StepResult& r = driver.receive(options.observer);
    transitions.write(step, tally.episode, writer.length(), obs, ag, bg, fg, action, r, driver.achievedGoal());
    writer.add(action, bg, fg, r, driver.achievedGoal());
    tally.add(r, *env_);
    progress.goal_switches += driver.switched() ? 1 : 0;
    if (driver.ended()) finishEpisode(tally, driver, writer, train_csv, progress);
    const long done = step + 1;
    if (done % 1000 == 0) train_csv.row(done, done / line.elapsed());
    if (done % config_.eval_every == 0) evaluateAt(done);
    progress.step = done;
    progress.steps_per_second = done / line.elapsed();
    if (options.observer != nullptr) options.observer->onStep(progress);
    line.tick(done, progress.success_rate);
  }
  if (config_.steps % config_.eval_every != 0) evaluateAt(config_.steps);
}

Vector Trainer::randomAction() {
  Vector action(env_->actionDim());
  for (Eigen::Index k = 0; k < action.size(); ++k) action[k] = static_cast<float>(rngs_.act.uniform(-1.0, 1.0));
  return action;
}

void Trainer::learn(TrainCsv& csv, TrainProgress& progress) {
  for (int u = 0; u < config_.updates_per_step; ++u) {
    SampledGoals sg;
    const SacBatch b = buffer_->sample(config_.sac.batch_size, policy_->inputs(), rngs_.learn, &sg);
    const SacStats st = policy_->sac().update(b, rngs_.learn);
    csv.update(st, sg, config_.sac.batch_size);
    progress.last_update = st;
  }
}

void Trainer::finishEpisode(const EpisodeTally& tally, const EpisodeDriver& driver, EpisodeWriter& writer, TrainCsv& csv,
                            TrainProgress& progress) {
  ++progress.episodes;
  csv.episode(tally.ret, tally.success, writer.length(), driver.tracker().switches());
  buffer_->add(writer.finish());
}

void EpisodeTally::start(EpisodeDriver& driver, EpisodeWriter& writer) {
  driver.reset();
  writer.begin(driver.obs(), driver.achievedGoal(), driver.envGoal());
  ret = 0;
  success = false;
  ++episode;
}

void EpisodeTally::add(const StepResult& r, const Env& rules) {
  ret += r.reward;
  success = success || (r.terminal && !rules.failed(r.obs));
}

}  // namespace gcp::core
