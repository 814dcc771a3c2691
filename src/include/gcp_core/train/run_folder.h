#pragma once
#include <memory>
#include <string>

#include "gcp_core/agent/policy.h"
#include "gcp_core/env/env.h"
#include "gcp_core/planner/planner.h"
#include "gcp_core/sac/sac.h"
#include "gcp_core/train/train_config.h"

namespace gcp::core {

/// Save / load the learner's state with a header naming the step; atomic (written beside, then renamed).
void saveCheckpoint(const std::string& path, const Sac& sac, long step);
long loadCheckpoint(const std::string& path, Sac& sac);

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
