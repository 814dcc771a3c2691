#pragma once
#include <atomic>
#include <iosfwd>
#include <memory>
#include <optional>
#include <set>
#include <string>

#include "gcp_core/agent/goal_tracker.h"
#include "gcp_core/agent/policy.h"
#include "gcp_core/agent/xgc.h"
#include "gcp_core/env/env.h"
#include "gcp_core/planner/planner.h"
#include "gcp_core/replay/episode_buffer.h"
#include "gcp_core/sac/sac.h"
#include "gcp_core/train/episode_driver.h"
#include "gcp_core/train/evaluator.h"
#include "gcp_core/train/run_folder.h"
#include "gcp_core/train/run_logs.h"
#include "gcp_core/train/step_source.h"
#include "gcp_core/train/train_config.h"
#include "gcp_core/util/run_rngs.h"

namespace gcp::core {

/// The training episode in progress: its number, return and success (the environment's goal reached, no failure).
struct EpisodeTally {
  long episode = 0;
  double ret = 0;
  bool success = false;
  int steps = 0;  ///< the environment's steps so far (the stored ones can be fewer: absorbing_once)
  /// Count the training episode `driver` has just started, and begin storing it.
  void begin(const EpisodeDriver& driver, EpisodeWriter& writer);
  void add(const StepResult& r, const Env& rules);
};

/// How a training run is driven and what it writes besides its logs.
struct RunOptions {
  StepSource* source = nullptr;      ///< where steps come from; nullptr: the trainer's own Env
  TrainObserver* observer = nullptr;  ///< told about every step and goal switch
  std::string log_prefix = "gcp_train";
  bool transitions = false;  ///< also write transitions.csv: every stored step, floats to round-trip precision
  /// Also keep each evaluation's checkpoint as checkpoints/STEP.bin, for probes along the evaluation curve
  /// (gcp_eval --checkpoint RUN/checkpoints/STEP.bin); the run is the same either way.
  bool keep_checkpoints = false;
  /// Continue the run in the folder from its resume.bin (resume.bin.prev where that is damaged), appending to its
  /// CSVs; the result is the run an uninterrupted process would have made.
  bool resume = false;
  /// Start afresh even where the folder already holds a run (without it, or resume, such a folder is refused).
  bool overwrite = false;
  /// What started this session, for meta.yaml (gcp_train's command line, agent_node's node).
  std::string command;
  /// Draw each update's next HER batch before the update and complete it (rewards, the planner's bg', inputs) on a
  /// second thread while the update runs. The run is the same, byte for byte, either way. Auto: where the
  /// planner answers from another process (Planner::remote()), whose round trips it then hides.
  enum class Overlap { Auto, On, Off } overlap = Overlap::Auto;
  /// Also write resume.bin at the first episode end once this many seconds have passed since the last one (0: at
  /// every episode end; negative: only after evaluations), so that a killed run loses little even where
  /// evaluations are far apart. Snapshots only write files: the run is the same, byte for byte, whatever this is.
  double snapshot_seconds = 300;
  /// Set (to a signal's number, asynchronously: gcp_train's and agent_node's SIGINT/SIGTERM handlers) to stop the
  /// run at the next episode end, after writing resume.bin; run() then returns false. Where the source loses its
  /// simulator meanwhile (roslaunch stops sim_node with the agent), or gives up waiting for it with SourceLost (a
  /// source does so only once this is set), the episode in progress is dropped, as any lost episode is, and the run
  /// stops there. nullptr: the run goes to its end.
  const std::atomic<int>* stop = nullptr;
};

/// RunOptions::Overlap from its name (auto, on, off); otherwise UsageError naming `what` (the flag or parameter).
RunOptions::Overlap overlapFromName(const std::string& name, const std::string& what);

/// Format version of resume.bin (2: value.csv's size after the best success).
constexpr std::uint32_t kResumeVersion = 2;

/// One training run of Algorithm 1: act with the goal tracker, store whole episodes, one SAC update per
/// step after the random phase, periodic evaluation, CSV logs and checkpoints in a run folder: the latest
/// (checkpoint.bin) and the one of the highest evaluation success, the latest on ties (best.bin). At the first
/// episode end after each evaluation (and at the end) it writes resume.bin: the learner with its optimiser, the
/// replay buffer, every random stream, the counters and the CSVs' sizes, from which a killed run resumes exactly.
/// Each step's update uses the episodes finished before that step, so it can run while the step is
/// being simulated (see StepSource).
class Trainer {
 public:
  /// `planner`: the planner of the acting-time tracker and of HER's bg' (nullptr: the environment's own).
  explicit Trainer(TrainConfig config, std::unique_ptr<Planner> planner = nullptr);
  /// Train config.steps environment steps, writing out/config.yaml, train.csv, eval.csv, checkpoint.bin, best.bin,
  /// resume.bin; or continue them (options.resume). Returns true when the run is complete, false when options.stop
  /// stopped it (resume.bin written: options.resume continues it exactly).
  bool run(const std::string& out, std::ostream& log, const RunOptions& options = {});

  const TrainConfig& config() const { return config_; }
  Policy& policy() { return *policy_; }
  Sac& sac() { return policy_->sac(); }
  Env& evalEnv() { return *eval_env_; }
  const Planner& planner() const { return policy_->planner(); }
  const AgentSpec& spec() const { return policy_->spec(); }
  const InputBuilder& inputs() const { return policy_->inputs(); }
  const EpisodeBuffer& buffer() const { return *buffer_; }
  /// Episodes per evaluation case: eval_episodes, or 1 where the policy is deterministic and so is the environment.
  int episodesPerCase(bool deterministic) const { return core::episodesPerCase(config_, *eval_env_, deterministic); }
  /// Evaluate the current policy on the environment's evaluation set as the evaluation at `step` does: the
  /// stochastic policy (the paper's protocol), or tanh of its mean.
  EvalSummary evaluateNow(long step, bool deterministic);

 private:
  Vector randomAction();
  /// updates_per_step SAC updates on HER-relabelled batches, logged to train.csv.
  void learn(TrainCsv& csv, TrainProgress& progress);
  /// A batch for the update, with what it sampled.
  struct Batch {
    SacBatch b;
    SampledGoals sg;
  };
  /// The next update's batch, drawn and completed during the update before (RunOptions::overlap), with the
  /// learning stream as it was before its draws.
  struct Prefetch {
    Rng before;
    Batch batch;
  };
  /// Forget the prefetched batch and rewind the learning stream to before its draws: the buffer is about to
  /// change (the batch would have been drawn from the new one), or the streams are saved (a resumed run has no
  /// prefetched batch).
  void dropPrefetch();
  void finishEpisode(const EpisodeTally& tally, const EpisodeDriver& driver, EpisodeWriter& writer, TrainCsv& csv,
                     TrainProgress& progress);
  /// A training episode's start; where the planner refuses its start and goal, noted, and another is drawn.
  void startEpisode(EpisodeTally& tally, EpisodeDriver& driver, EpisodeWriter& writer, TrainCsv& csv);
  /// The driver's receive(); where the source lost its simulator, what it said (logged unless a stop is asked for: `stop`).
  std::optional<std::string> receive(EpisodeDriver& driver, TrainObserver* observer, long step, const std::atomic<int>* stop);
  /// Log the first planner refusal of each kind (episode start, acting, HER's bg') with its query.
  void noteRefusal(const std::string& kind, const std::string& message);
  struct Logs;
  class Session;  ///< run()'s loop over the steps left
  /// A fresh folder (prepareFolder, config.yaml), or the resume state of the run in it (options.resume).
  std::optional<StateReader> openFolder(const std::string& out, std::ostream& log, const RunOptions& options, TrainProgress& progress,
                                        EpisodeTally& tally);
  /// Refuse a folder that holds a run unless `overwrite`; then clear the state files of the run it replaces.
  void prepareFolder(const std::string& out, bool overwrite) const;
  /// resume.bin of `out` (or resume.bin.prev, with a warning, where the first is missing or damaged), checked
  /// against this trainer's configuration, with the learner, streams and buffer restored from it.
  StateReader restore(const std::string& out, std::ostream& log, const std::string& prefix, TrainProgress& progress,
                      EpisodeTally& tally);
  void saveResume(const std::string& out, const TrainProgress& progress, const EpisodeTally& tally, Logs& logs);

  TrainConfig config_;
  RunRngs rngs_;
  std::unique_ptr<Env> env_, eval_env_;
  std::unique_ptr<Policy> policy_;
  std::unique_ptr<EpisodeBuffer> buffer_;
  std::ostream* log_ = nullptr;  ///< run()'s log, for warnings
  std::string log_prefix_;
  std::set<std::string> refusal_kinds_;  ///< kinds of refusal already logged
  bool overlap_ = false;                 ///< RunOptions::overlap, resolved
  std::optional<Prefetch> prefetch_;
};

/// One training run into the folder `out`: what gcp_train does, and agent_node's train mode through ROS
/// (options.source: sim_node; `planner`: planner_node's client, or nullptr for the environment's own). Returns
/// Trainer::run's answer: true when the run is complete, false when options.stop stopped it.
inline bool train(const TrainConfig& config, std::unique_ptr<Planner> planner, const std::string& out, std::ostream& log,
                  const RunOptions& options = {}) {
  return Trainer(config, std::move(planner)).run(out, log, options);
}

}  // namespace gcp::core
