#include "gcp_core/train/episode_driver.h"

namespace gcp::core {

EpisodeDriver::EpisodeDriver(StepSource& source, const Env& rules, const Planner& planner, const AgentSpec& spec)
    : source_(source), rules_(rules), tracker_(planner, spec) {}

void EpisodeDriver::start(const EpisodeStart& s0) {
  tracker_.reset(s0.achieved_goal, s0.env_goal);
  obs_ = s0.obs;
  ag_ = s0.achieved_goal;
  env_goal_ = s0.env_goal;
  ended_ = switched_ = false;
  steps_ = 0;
  refusal_.clear();
}

const StepResult& EpisodeDriver::receive(TrainObserver* observer) {
  last_ = source_.finish();
  ++steps_;
  obs_ = last_.obs;
  ag_ = last_.achieved_path.col(last_.achieved_path.cols() - 1);
  ended_ = last_.terminal || last_.truncated;
  try {
    switched_ = !ended_ && tracker_.update(rules_, last_);
  } catch (const PlanRefused& e) {
    refusal_ = e.what();
    switched_ = false;
    ended_ = last_.truncated = true;
  }
  if (switched_ && observer != nullptr) observer->onSwitch(tracker_.lastSwitch());
  return last_;
}

}  // namespace gcp::core
