#include "gcp_core/train/trainer.h"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <future>
#include <optional>
#include <sstream>
#include <utility>

#include "gcp_core/env/registry.h"
#include "gcp_core/train/run_folder.h"
#include "gcp_core/train/run_meta.h"

namespace gcp::core {
namespace fs = std::filesystem;
namespace {
/// config.yaml's text, which a resume state must have been written under.
std::string configText(const TrainConfig& c) {
  std::ostringstream o;
  o << c.toYaml();
  return o.str();
}

/// Where her.clip_final or her.clip_all is set but cannot bind (targetClipsApply), why: a config shared by a sweep's
/// agents sets them for all, so this warns, not refuses. Empty where they bind or are not set.
std::string unboundClips(const TrainConfig& c, const AgentSpec& spec, const Env& env) {
  if ((!c.her.clip_final && !c.her.clip_all) || targetClipsApply(spec, env)) return "";
  const std::string keys = c.her.clip_final && c.her.clip_all ? "her.clip_final and her.clip_all bind"
                           : c.her.clip_all                   ? "her.clip_all binds"
                                                              : "her.clip_final binds";
  if (!spec.twoGoals())
    return keys + " two-goal agents (gcpN, gcp_final) only; " + c.agent + " trains with its targets unclipped";
  return keys + " goal-terminal environments only; on " + c.env + " the targets stay unclipped";
}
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

/// The files a run appends to.
struct Trainer::Logs {
  TrainCsv train;
  EvalLog evals;
  TransitionsCsv transitions;
};

/// One session of a run (one call of run(), one entry of meta.yaml's sessions): the loop of Algorithm 1 over the
/// steps left, with the folder's files and counters that run() opened.
class Trainer::Session {
 public:
  Session(Trainer& t, const std::string& out, std::ostream& log, const RunOptions& options, TrainProgress& progress,
          EpisodeTally& tally, Logs& logs, bool resumed)
      : t_(t),
        out_(out),
        log_(log),
        options_(options),
        progress_(progress),
        tally_(tally),
        logs_(logs),
        resumed_(resumed),
        meta_(fs::path(out), options.command, t.config_.threads, resumed),
        line_(log, options.log_prefix, t.config_.progress_seconds, t.config_.steps, progress.step),
        local_(*t.env_),  // env_ holds the rules (goal reached, failure) whichever simulator steps
        driver_(options.source != nullptr ? *options.source : local_, *t.env_, t.policy_->planner(), t.policy_->spec()),
        writer_(t.config_.her.absorbing_once) {}

  /// The steps left, to the end (true) or to the stop asked for (false: resume.bin written).
  bool train() {
    if (!resumed_) evaluateAt(0);
    const long steps = t_.config_.steps;
    for (long step = progress_.step; step < steps; ++step) {
      if (!std::exchange(in_episode_, true)) {
        if (const auto lost = beginEpisode()) return stopAt(progress_.step, false, *lost);
      }
      if (const auto lost = takeStep(step)) {                        // this step again, in a new episode
        if (stopping()) return stopAt(progress_.step, true, *lost);  // as the run would go on: a new episode
        in_episode_ = false;
        --step;
        continue;
      }
      const long done = step + 1;
      count(done);
      if (!in_episode_ && stopping() && done < steps) return stopAt(done, false, "");  // nothing in progress to keep
      if (!in_episode_) snapshotIfDue();
      if (options_.observer != nullptr) options_.observer->onStep(progress_);
      line_.tick(done, progress_.success_rate);
    }
    if (steps % t_.config_.eval_every != 0) evaluateAt(steps);
    t_.saveResume(out_, progress_, tally_, logs_);  // a resume of a finished run has nothing left to do
    meta_.finish();
    return true;
  }

 private:
  /// A new training episode; where the source gave up waiting for its simulator, what it said.
  std::optional<std::string> beginEpisode() {
    try {
      t_.startEpisode(tally_, driver_, writer_, logs_.train);
      return std::nullopt;
    } catch (const SourceLost& e) {  // a source gives up waiting for its simulator only when a stop is asked for
      if (!stopping()) throw;
      return e.what();
    }
  }

  /// Step `step`: act, send the action, learn while it is simulated, store what came back. Where the source lost
  /// its simulator, what it said (nothing is stored).
  std::optional<std::string> takeStep(long step) {
    const TrainConfig& c = t_.config_;
    const auto [bg, fg] = driver_.conditioning();
    const Vector obs = driver_.obs(), ag = driver_.achievedGoal();  // s_t, as the step moves the driver on
    const Vector action = step < c.random_steps ? t_.randomAction() : t_.policy_->act(obs, ag, bg, fg, false, t_.rngs_.act);
    driver_.send(action);
    // the update sees only finished episodes, none of which this step can change
    if (step + 1 > c.random_steps && t_.buffer_->transitions() > 0) t_.learn(logs_.train, progress_);
    if (auto lost = t_.receive(driver_, options_.observer, step, options_.stop)) return lost;
    const StepResult& res = driver_.last();
    if (writer_.add(action, bg, fg, res, driver_.achievedGoal()))
      logs_.transitions.write(step, tally_.episode, writer_.length() - 1, obs, ag, bg, fg, action, res, driver_.achievedGoal());
    tally_.add(res, *t_.env_);
    progress_.goal_switches += driver_.switched() ? 1 : 0;
    if (driver_.ended()) t_.finishEpisode(tally_, driver_, writer_, logs_.train, progress_);
    in_episode_ = !driver_.ended();
    return std::nullopt;
  }

  /// `done` steps taken: train.csv's row every 1000, the evaluation when due, the counters.
  void count(long done) {
    if (done % 1000 == 0) logs_.train.row(done, line_.rate(done));
    if (done % t_.config_.eval_every == 0) evaluateAt(done);
    progress_.step = done;
    progress_.steps_per_second = line_.rate(done);
  }

  void evaluateAt(long step) {
    progress_.success_rate = logs_.evals.record(step, t_.evaluateNow(step, false), t_.evaluateNow(step, true), t_.policy_->sac());
    snapshot_due_ = true;
  }

  /// Between episodes: resume.bin after an evaluation, and every snapshot_seconds.
  void snapshotIfDue() {
    const double since = std::chrono::duration<double>(std::chrono::steady_clock::now() - last_snapshot_).count();
    if (!snapshot_due_ && !(options_.snapshot_seconds >= 0 && since >= options_.snapshot_seconds)) return;
    t_.saveResume(out_, progress_, tally_, logs_);
    last_snapshot_ = std::chrono::steady_clock::now();
    snapshot_due_ = false;
  }

  bool stopping() const { return options_.stop != nullptr && options_.stop->load() != 0; }

  /// A stop asked for: resume.bin written where nothing is in progress (an episode end, or the episode in progress
  /// `dropped` because no more states come: its simulator stopped too); returns run()'s false. `why`: what the
  /// source said, if anything.
  bool stopAt(long done, bool dropped, const std::string& why) {
    t_.saveResume(out_, progress_, tally_, logs_);
    const int signal = options_.stop->load();
    meta_.finish("signal " + std::to_string(signal) + " at step " + std::to_string(done));
    log_ << "[" << options_.log_prefix << "] stopped at step " << done << "/" << t_.config_.steps << " (signal " << signal
         << "), " << (dropped ? "the episode in progress dropped" : "at an episode end") << (why.empty() ? "" : " (" + why + ")")
         << ": " << out_ << "/resume.bin holds the run; gcp_train --resume " << out_ << " continues it exactly" << std::endl;
    return false;
  }

  Trainer& t_;
  const std::string& out_;
  std::ostream& log_;
  const RunOptions& options_;
  TrainProgress& progress_;
  EpisodeTally& tally_;
  Logs& logs_;
  const bool resumed_;
  RunMeta meta_;
  ProgressLine line_;
  LocalStepSource local_;
  EpisodeDriver driver_;
  EpisodeWriter writer_;
  bool snapshot_due_ = false, in_episode_ = false;
  std::chrono::steady_clock::time_point last_snapshot_ = std::chrono::steady_clock::now();
};

bool Trainer::run(const std::string& out, std::ostream& log, const RunOptions& options) {
  const fs::path dir(out);
  const RunFolderLock lock(out);
  TrainProgress progress;
  EpisodeTally tally;
  std::optional<StateReader> state = openFolder(out, log, options, progress, tally);
  StateReader* r = state ? &*state : nullptr;
  Logs logs{TrainCsv(dir / "train.csv", r), EvalLog(dir, config_.env, config_.agent, r, options.keep_checkpoints),
            TransitionsCsv(options.transitions || r != nullptr ? dir / "transitions.csv" : fs::path(), r)};
  if (r != nullptr) r->expectEnd();
  progress.steps = config_.steps;
  if (progress.step >= config_.steps) {
    log << "[" << options.log_prefix << "] " << out << " is complete (" << config_.steps << " steps); nothing to resume" << std::endl;
    if (options.observer != nullptr) options.observer->onStep(progress);  // a node reports the run's end, not zeros
    return true;
  }
  return Session(*this, out, log, options, progress, tally, logs, r != nullptr).train();
}

std::optional<StateReader> Trainer::openFolder(const std::string& out, std::ostream& log, const RunOptions& options,
                                               TrainProgress& progress, EpisodeTally& tally) {
  log_ = &log;  // the run's log and prefix, for the steps below and the rest of the run
  log_prefix_ = options.log_prefix;
  if (const std::string why = unboundClips(config_, policy_->spec(), *env_); !why.empty())
    log << "[" << options.log_prefix << "] warning: " << why << std::endl;
  overlap_ = options.overlap == RunOptions::Overlap::On || (options.overlap == RunOptions::Overlap::Auto && policy_->planner().remote());
  if (options.resume) return restore(out, log, options.log_prefix, progress, tally);
  prepareFolder(out, options.overwrite);
  std::ofstream(fs::path(out) / "config.yaml") << config_.toYaml() << "\n";
  return std::nullopt;
}

void Trainer::prepareFolder(const std::string& out, bool overwrite) const {
  const fs::path dir(out);
  const char* kept[] = {"eval.csv", "train.csv", "checkpoint.bin", "best.bin", "resume.bin", "resume.bin.prev"};
  for (const char* f : kept) {
    if (overwrite || !fs::exists(dir / f)) continue;
    throw UsageError(out + " already holds a run (" + f + "): resume it (gcp_train --resume " + out +
                     ", agent_node _resume:=true) or replace it (gcp_train --force, agent_node _force:=true)");
  }
  makeFolder(out, "run folder");
  for (const std::string f : {"resume.bin", "checkpoint.bin", "best.bin", "transitions.csv"}) {
    fs::remove(dir / f);
    fs::remove(dir / (f + ".prev"));
  }
}

StateReader Trainer::restore(const std::string& out, std::ostream& log, const std::string& prefix, TrainProgress& progress,
                             EpisodeTally& tally) {
  const std::string path = (fs::path(out) / "resume.bin").string();
  std::string problems;
  for (const std::string& p : {path, path + ".prev"}) {
    if (!fs::exists(p)) {
      problems += (problems.empty() ? "" : "; ") + p + " does not exist";
      continue;
    }
    std::optional<StateReader> r;
    try {
      r.emplace(readStateFile(p, "resume", kResumeVersion));
    } catch (const StateFileError& e) {
      problems += (problems.empty() ? "" : "; ") + std::string(e.what());
      continue;
    }
    if (r->str("configuration") != configText(config_))
      r->fail("written under another configuration than " + out + "/config.yaml holds now; restore that file or start afresh");
    if (!problems.empty()) log << "[" << prefix << "] warning: " << problems << "; resuming from the one before, " << p << std::endl;
    progress.step = r->count("step", config_.steps);
    tally.episode = r->pod<std::int64_t>("episode counter");
    progress.episodes = r->pod<std::int64_t>("episode counter");
    progress.goal_switches = r->pod<std::int64_t>("switch counter");
    progress.success_rate = r->pod<double>("latest success");
    policy_->sac().load(*r);
    for (Rng* g : {&rngs_.env, &rngs_.act, &rngs_.learn}) g->load(*r);
    buffer_->load(*r);
    log << "[" << prefix << "] resuming " << out << " at step " << progress.step << " (" << buffer_->transitions()
        << " stored transitions)" << std::endl;
    return std::move(*r);
  }
  throw StateFileError("cannot resume " + out + ": " + problems +
                       (problems.find("does not exist") != std::string::npos && !fs::exists(path + ".prev")
                            ? " (the run stopped before its first episode ended; start it again with --force)"
                            : ""));
}

void Trainer::saveResume(const std::string& out, const TrainProgress& progress, const EpisodeTally& tally, Logs& logs) {
  dropPrefetch();
  StateWriter w;
  w.str(configText(config_));
  w.pod(static_cast<std::int64_t>(progress.step));
  w.pod(static_cast<std::int64_t>(tally.episode));
  w.pod(static_cast<std::int64_t>(progress.episodes));
  w.pod(static_cast<std::int64_t>(progress.goal_switches));
  w.pod(progress.success_rate);
  policy_->sac().save(w);
  for (const Rng* g : {&rngs_.env, &rngs_.act, &rngs_.learn}) g->save(w);
  buffer_->save(w);
  logs.train.save(w);
  logs.evals.save(w);
  logs.transitions.save(w);
  writeStateFile((fs::path(out) / "resume.bin").string(), "resume", kResumeVersion, w.data());
}

Vector Trainer::randomAction() {
  Vector action(env_->actionDim());
  for (Eigen::Index k = 0; k < action.size(); ++k) action[k] = static_cast<float>(rngs_.act.uniform(-1.0, 1.0));
  return action;
}

void Trainer::learn(TrainCsv& csv, TrainProgress& progress) {
  const int n = config_.sac.batch_size;
  const InputBuilder& inputs = policy_->inputs();
  for (int u = 0; u < config_.updates_per_step; ++u) {
    Batch batch;
    if (prefetch_) {
      batch = std::move(prefetch_->batch);
      prefetch_.reset();
    } else {
      batch.b = buffer_->sample(n, inputs, rngs_.learn, &batch.sg);
    }
    for (const auto& m : batch.sg.refusals) noteRefusal("HER's bg' (the sample is dropped from its batch)", m);
    if (batch.b.input.cols() == 0) continue;  // every sample refused
    // the stream's order is that of the serial loop: this batch, this update's noise, the next batch
    const SacNoise noise = policy_->sac().drawNoise(batch.b, rngs_.learn);
    std::future<Batch> next;
    Rng before = rngs_.learn;
    if (overlap_) {
      next = std::async(std::launch::async, [this, &inputs, draws = buffer_->drawBatch(n, rngs_.learn)] {
        Batch x;
        x.b = buffer_->complete(draws, inputs, &x.sg);
        return x;
      });
    }
    const SacStats st = policy_->sac().update(batch.b, noise);
    if (next.valid()) prefetch_ = Prefetch{before, next.get()};  // done before the step goes on to use the planner
    csv.update(st, batch.sg, n);
    progress.last_update = st;
  }
}

void Trainer::dropPrefetch() {
  if (!prefetch_) return;
  rngs_.learn = prefetch_->before;
  prefetch_.reset();
}

void Trainer::finishEpisode(const EpisodeTally& tally, const EpisodeDriver& driver, EpisodeWriter& writer, TrainCsv& csv,
                            TrainProgress& progress) {
  ++progress.episodes;
  if (!driver.refusal().empty()) {  // the episode ended there, truncated
    noteRefusal("a replan while acting (the episode ends there)", driver.refusal());
    csv.refusal();
  }
  csv.episode(tally.ret, tally.success, tally.steps, driver.tracker().switches());
  dropPrefetch();  // drawn from the buffer without this episode
  buffer_->add(writer.finish());
}

std::optional<std::string> Trainer::receive(EpisodeDriver& driver, TrainObserver* observer, long step,
                                            const std::atomic<int>* stop) {
  try {
    driver.receive(observer);
    return std::nullopt;
  } catch (const SourceLost& e) {
    if (log_ != nullptr && (stop == nullptr || stop->load() == 0))  // stopping: the run stops there instead, and says so
      *log_ << "[" << log_prefix_ << "] warning: " << e.what() << " at step " << step
            << "; the episode in progress is dropped and a new one started when the simulator answers" << std::endl;
    return e.what();
  }
}

void Trainer::startEpisode(EpisodeTally& tally, EpisodeDriver& driver, EpisodeWriter& writer, TrainCsv& csv) {
  for (int tries = 1;; ++tries) {
    try {
      driver.reset(rngs_.env);
    } catch (const PlanRefused& e) {
      if (tries == 1000) throw UsageError("the planner refused 1000 training starts in a row; the last: " + std::string(e.what()));
      noteRefusal("a training episode's start (another is drawn)", e.what());
      csv.refusal();
      continue;
    }
    if (config_.redraw_behind_starts && !env_->goalAhead(driver.obs(), driver.conditioning().first)) {
      if (tries == 1000)
        throw UsageError(
            "1000 training starts in a row had the plan's first goal behind the agent; this environment's starts "
            "cannot satisfy redraw_behind_starts: set it to false");
      continue;
    }
    tally.begin(driver, writer);
    return;
  }
}

void Trainer::noteRefusal(const std::string& kind, const std::string& message) {
  if (!refusal_kinds_.insert(kind).second || log_ == nullptr) return;
  *log_ << "[" << log_prefix_ << "] warning: the planner refused " << kind << ": " << message
        << " (counted in train.csv, planner_refusals; only the first of each kind is logged)" << std::endl;
}

RunOptions::Overlap overlapFromName(const std::string& name, const std::string& what) {
  if (name == "auto") return RunOptions::Overlap::Auto;
  if (name == "on") return RunOptions::Overlap::On;
  if (name == "off") return RunOptions::Overlap::Off;
  throw UsageError(what + " must be auto, on or off, not '" + name + "'");
}

void EpisodeTally::begin(const EpisodeDriver& driver, EpisodeWriter& writer) {
  writer.begin(driver.obs(), driver.achievedGoal(), driver.envGoal());
  ret = 0;
  success = false;
  steps = 0;
  ++episode;
}

void EpisodeTally::add(const StepResult& r, const Env& rules) {
  ret += r.reward;
  ++steps;
  success = success || (r.terminal && !rules.failed(r.obs));
}

}  // namespace gcp::core
