#pragma once
#include <memory>
#include <string>

#include "gcp_core/agent/policy.h"
#include "gcp_core/env/env.h"
#include "gcp_core/planner/planner.h"
#include "gcp_core/sac/sac.h"
#include "gcp_core/train/train_config.h"
#include "gcp_core/util/state_file.h"

namespace gcp::core {

/// Create a folder (and its parents) to write into; throws UsageError naming it and why it cannot be made (a file
/// in the way, no permission, a read-only file system).
void makeFolder(const std::string& dir, const std::string& what);

/// An exclusive lock on a run folder (flock on DIR/.lock) for as long as it lives, so that two processes never
/// train into one folder; the kernel drops it when the process dies, however it dies.
class RunFolderLock {
 public:
  /// Throws UsageError when another process holds the folder.
  explicit RunFolderLock(const std::string& dir);
  ~RunFolderLock();
  RunFolderLock(const RunFolderLock&) = delete;
  RunFolderLock& operator=(const RunFolderLock&) = delete;

 private:
  int fd_ = -1;
};

/// What a policy checkpoint says about itself besides the learner's state.
struct CheckpointInfo {
  long step = 0;
  std::string env, agent;  ///< the run's; empty in checkpoints written before state files
};
/// Format version of policy checkpoints (checkpoint.bin, best.bin).
constexpr std::uint32_t kPolicyVersion = 1;

/// A policy checkpoint: a state file (version, shapes, checksum, written atomically with the previous one kept as
/// path.prev) holding the step, the run's environment and agent, networks, optimiser moments and temperature.
void saveCheckpoint(const std::string& path, const Sac& sac, const CheckpointInfo& info);
/// Load a policy checkpoint into `sac` (whose shapes it must match); reads older unversioned checkpoints too.
/// Throws StateFileError naming the file and the problem.
CheckpointInfo loadCheckpoint(const std::string& path, Sac& sac);

/// The checkpoint a --checkpoint value names in a run folder: latest (checkpoint.bin), best (best.bin) or a file.
/// Throws UsageError when best.bin is missing (a run made before it was kept).
std::string checkpointPath(const std::string& run, const std::string& which);

/// Episodes per evaluation case: eval_episodes, or 1 where the policy is deterministic and so is the environment.
inline int episodesPerCase(const TrainConfig& config, const Env& env, bool deterministic) {
  return deterministic && env.deterministic() ? 1 : config.eval_episodes;
}

/// A run folder's trained policy and the environment it acts in (its rules, and its simulator in process).
struct LoadedRun {
  TrainConfig config;
  std::unique_ptr<Env> env;
  std::unique_ptr<Policy> policy;
  std::string checkpoint;  ///< the file loaded
  long step = 0;           ///< the training step it was written at
};

/// Read RUN/config.yaml, build its environment and planner and load the checkpoint `which` (checkpointPath).
/// `planner_type` (graph | line | ompl) replaces the run's planner.type; `planner`, when given, replaces the
/// planner altogether (agent_node's planner_node client). Sets Eigen's threads to the run's. Throws UsageError for a
/// folder that is not a run.
LoadedRun loadRun(const std::string& run, const std::string& which = "latest", const std::string& planner_type = "",
                  std::unique_ptr<Planner> planner = nullptr);

}  // namespace gcp::core
