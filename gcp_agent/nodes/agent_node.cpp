// agent_node (mode execute): runs a trained policy through the ROS graph, without learning.
//   ~run (string, required)     run folder written by gcp_train (config.yaml, checkpoint.bin)
//   ~episodes (int, 1)          episodes per evaluation case
//   ~listeners (int, 0)         wait until this many nodes subscribe to goal_switch (a recorder, a test)
// Talks to sim_node (service reset, topics state / action) and planner_node (service plan_path), tracks
// bg / fg with the core's GoalTracker, publishes every switch on goal_switch and, when done, a latched
// gcp_msgs/TrainingStatus on status with the success rate over the environment's evaluation set.
#include <gcp_msgs/Action.h>
#include <gcp_msgs/GoalSwitch.h>
#include <gcp_msgs/NextGoals.h>
#include <gcp_msgs/PlanPath.h>
#include <gcp_msgs/Reset.h>
#include <gcp_msgs/State.h>
#include <gcp_msgs/TrainingStatus.h>
#include <ros/ros.h>

#include <condition_variable>
#include <deque>
#include <filesystem>
#include <mutex>

#include "gcp_core/agent/goal_tracker.h"
#include "gcp_core/train/trainer.h"
#include "gcp_core/util/yaml_util.h"

namespace gcp::agent {

/// A core Planner whose answers come from planner_node's services.
class RosPlanner : public core::Planner {
 public:
  explicit RosPlanner(int goal_dim) : goal_dim_(goal_dim) {}
  int goalDim() const override { return goal_dim_; }
  core::PlanResult plan(const Eigen::Ref<const core::Vector>& from, const Eigen::Ref<const core::Vector>& goal) const override {
    gcp_msgs::PlanPath srv;
    srv.request.achieved_goal.assign(from.data(), from.data() + from.size());
    srv.request.final_goal.assign(goal.data(), goal.data() + goal.size());
    core::PlanResult r;
    if (!ros::service::call("plan_path", srv)) {
      r.message = "plan_path service call failed (is planner_node running?)";
      return r;
    }
    r.ok = srv.response.success;
    r.message = srv.response.message;
    if (r.ok) r.goals = Eigen::Map<const core::Matrix>(srv.response.goals.data(), goal_dim_, static_cast<Eigen::Index>(srv.response.goals.size()) / goal_dim_);
    return r;
  }

 private:
  int goal_dim_;
};

/// Execute-mode agent: the loop of core::runEpisode with the simulator and planner behind ROS.
class AgentRos {
 public:
  AgentRos(ros::NodeHandle& nh, ros::NodeHandle& pnh) {
    std::string run;
    if (!pnh.getParam("run", run)) throw core::UsageError("~run is required: a run folder written by gcp_train");
    pnh.param("episodes", episodes_, 1);
    pnh.param("listeners", listeners_, 0);
    if (episodes_ < 1) throw core::UsageError("~episodes must be >= 1");
    const std::filesystem::path dir(run);
    if (!std::filesystem::exists(dir / "config.yaml")) throw core::UsageError(run + " has no config.yaml; is it a gcp_train run folder?");
    trainer_ = std::make_unique<core::Trainer>(core::TrainConfig::fromYaml(core::loadYamlFile((dir / "config.yaml").string())));
    step_ = core::loadCheckpoint((dir / "checkpoint.bin").string(), trainer_->sac());
    planner_ = std::make_unique<RosPlanner>(trainer_->evalEnv().goalDim());
    action_pub_ = nh.advertise<gcp_msgs::Action>("action", 10);
    switch_pub_ = nh.advertise<gcp_msgs::GoalSwitch>("goal_switch", 100);
    status_pub_ = nh.advertise<gcp_msgs::TrainingStatus>("status", 1, true);
    state_sub_ = nh.subscribe("state", 100, &AgentRos::onState, this);
  }

  /// Run every evaluation case; returns the success rate.
  double execute() {
    ros::service::waitForService("reset");
    ros::service::waitForService("plan_path");
    const ros::WallTime give_up = ros::WallTime::now() + ros::WallDuration(30);
    while (ros::ok() && (action_pub_.getNumSubscribers() == 0 || static_cast<int>(switch_pub_.getNumSubscribers()) < listeners_)) {
      if (ros::WallTime::now() > give_up)
        throw std::runtime_error("within 30 s: " + std::to_string(action_pub_.getNumSubscribers()) + " subscribers on action (sim_node), " +
                                 std::to_string(switch_pub_.getNumSubscribers()) + " of " + std::to_string(listeners_) + " on goal_switch");
      ros::WallDuration(0.05).sleep();
    }
    if (listeners_ > 0) ros::WallDuration(1.0).sleep();  // their subscriptions to state settle too
    const core::Env& env = trainer_->evalEnv();  // the rules (goal reached, failure) of the same environment
    const core::AgentSpec& spec = trainer_->spec();
    const auto cases = env.evalCases();
    int ok = 0, total = 0;
    for (std::size_t ci = 0; ci < cases.size(); ++ci)
      for (int k = 0; k < episodes_ && ros::ok(); ++k) {
        gcp_msgs::Reset reset;
        reset.request.use_eval_case = true;
        reset.request.eval_case = static_cast<std::uint32_t>(ci);
        if (!ros::service::call("reset", reset) || !reset.response.success)
          throw std::runtime_error("sim reset failed: " + reset.response.message);
        gcp_msgs::State s = reset.response.state;
        core::GoalTracker tracker(*planner_, spec);
        tracker.reset(vec(s.achieved_goal), vec(s.env_goal));
        bool reached = false, failed = false;
        while (ros::ok()) {
          const core::Vector obs = vec(s.observation), ag = vec(s.achieved_goal);
          const core::Vector bg = spec.twoGoals() ? tracker.bg() : tracker.goal();
          const core::Vector fg = spec.twoGoals() ? tracker.fg() : bg;
          const core::Vector a = trainer_->sac().act(trainer_->inputs().build(obs, ag, bg, fg), true, rng_).col(0);
          gcp_msgs::Action msg;
          msg.episode = s.episode;
          msg.step = s.step;
          msg.values.assign(a.data(), a.data() + a.size());
          action_pub_.publish(msg);
          s = next(s.episode, s.step + 1);
          core::StepResult r;
          r.obs = vec(s.observation);
          r.achieved_path = Eigen::Map<const core::Matrix>(s.achieved_path.data(), env.goalDim(),
                                                           static_cast<Eigen::Index>(s.achieved_path.size()) / env.goalDim());
          r.terminal = s.terminal;
          r.truncated = s.truncated;
          reached = reached || env.reached(r.achieved_path, vec(s.env_goal));
          failed = failed || env.failed(r.obs);
          if (s.terminal || s.truncated) break;
          if (tracker.update(env, r)) publishSwitch(s, tracker);
        }
        ++total;
        ok += reached && !failed;
        ROS_INFO("agent_node: case %zu episode %d: %s", ci, k, reached && !failed ? "reached" : "missed");
      }
    const double rate = total > 0 ? static_cast<double>(ok) / total : 0.0;
    gcp_msgs::TrainingStatus st;
    st.header.stamp = ros::Time::now();
    st.steps = static_cast<std::uint64_t>(step_);
    st.success_rate = static_cast<float>(rate);
    st.temperature = trainer_->sac().alpha();
    st.goal_switches = switches_;
    status_pub_.publish(st);
    ROS_INFO("agent_node: success_rate: %g over %d episodes (checkpoint step %ld), %lu goal switches published", rate, total, step_,
             static_cast<unsigned long>(switches_));
    return rate;
  }

 private:
  static core::Vector vec(const std::vector<float>& v) { return Eigen::Map<const core::Vector>(v.data(), static_cast<Eigen::Index>(v.size())); }

  void onState(const gcp_msgs::State& s) {
    std::lock_guard<std::mutex> l(m_);
    states_.push_back(s);
    cv_.notify_all();
  }
  /// Wait for the state (episode, step), dropping older ones (the reset state also comes on the topic).
  gcp_msgs::State next(std::uint32_t episode, std::uint32_t step) {
    std::unique_lock<std::mutex> l(m_);
    for (;;) {
      while (!states_.empty()) {
        gcp_msgs::State s = states_.front();
        states_.pop_front();
        if (s.episode == episode && s.step == step) return s;
      }
      if (!cv_.wait_for(l, std::chrono::seconds(10), [&] { return !states_.empty(); }) || !ros::ok())
        throw std::runtime_error("no state for episode " + std::to_string(episode) + " step " + std::to_string(step) + " within 10 s (is sim_node in lockstep mode?)");
    }
  }
  void publishSwitch(const gcp_msgs::State& s, const core::GoalTracker& t) {
    const core::GoalSwitch& sw = t.lastSwitch();
    gcp_msgs::GoalSwitch m;
    m.header.stamp = s.header.stamp;
    m.episode = s.episode;
    m.step = s.step;
    m.previous_bg.assign(sw.previous_bg.data(), sw.previous_bg.data() + sw.previous_bg.size());
    m.new_bg.assign(sw.new_bg.data(), sw.new_bg.data() + sw.new_bg.size());
    m.fg.assign(sw.fg.data(), sw.fg.data() + sw.fg.size());
    m.plan_left = static_cast<std::uint32_t>(sw.plan_left);
    m.reason = "reached";
    switch_pub_.publish(m);
    ++switches_;
  }

  std::unique_ptr<core::Trainer> trainer_;
  std::unique_ptr<RosPlanner> planner_;
  long step_ = 0;
  int episodes_ = 1;
  int listeners_ = 0;
  std::uint64_t switches_ = 0;
  core::Rng rng_{0};
  ros::Publisher action_pub_, switch_pub_, status_pub_;
  ros::Subscriber state_sub_;
  std::mutex m_;
  std::condition_variable cv_;
  std::deque<gcp_msgs::State> states_;
};

}  // namespace gcp::agent

int main(int argc, char** argv) {
  ros::init(argc, argv, "agent_node");
  ros::NodeHandle nh, pnh("~");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  try {
    gcp::agent::AgentRos node(nh, pnh);
    node.execute();
    ros::waitForShutdown();  // keep the latched status available
  } catch (const std::exception& e) {
    ROS_FATAL("agent_node: %s", e.what());
    return 2;
  }
  return 0;
}
