#include "ros_sim.h"

#include <gcp_msgs/Action.h>

#include <chrono>
#include <cmath>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "msg_util.h"

namespace gcp::agent {

RosSim::RosSim(ros::NodeHandle& nh, const core::Env& rules, const Patience& patience) : rules_(rules), patience_(patience) {
  action_pub_ = nh.advertise<gcp_msgs::Action>("action", 10);
  state_sub_ = nh.subscribe("state", 100, &RosSim::onState, this, ros::TransportHints().tcpNoDelay());
  reset_ = nh.serviceClient<gcp_msgs::Reset>("reset", true);
}

void RosSim::connect(double seconds) {
  const ros::WallTime give_up = ros::WallTime::now() + ros::WallDuration(seconds);
  while (ros::ok() && (!reset_.exists() || action_pub_.getNumSubscribers() == 0 || state_sub_.getNumPublishers() == 0)) {
    if (patience_.stopping() != 0)
      throw core::SourceLost("sim_node not connected at the stop (signal " + std::to_string(patience_.stopping()) + ")");
    if (ros::WallTime::now() > give_up)
      throw std::runtime_error("sim_node not connected within " + std::to_string(static_cast<int>(seconds)) +
                               " s (reset service, state and action topics): is it running, in lockstep mode?");
    ros::WallDuration(0.05).sleep();
  }
}

core::EpisodeStart RosSim::reset(core::Rng& draw) {
  gcp_msgs::Reset::Request req;
  const std::string state = draw.bytes();
  req.draw_state.assign(state.begin(), state.end());
  gcp_msgs::Reset::Response res;
  const core::EpisodeStart s = start(req, &res);
  if (res.draw_state.empty())
    throw core::UsageError("sim_node answered a training draw without its draw_state: it is older than this agent_node; rebuild both");
  draw.setBytes(std::string(res.draw_state.begin(), res.draw_state.end()), "sim_node's reset answer");
  return s;
}

core::EpisodeStart RosSim::resetTo(const core::EvalCase& c) {
  gcp_msgs::Reset::Request req;
  req.start = floats(c.start);
  req.goal = floats(c.goal);
  return start(req);
}

void RosSim::begin(const core::Vector& action) {
  gcp_msgs::Action msg;
  msg.episode = last_.episode;
  msg.step = last_.step;
  msg.values = floats(action);
  action_pub_.publish(msg);
}

core::StepResult toStepResult(const gcp_msgs::State& s, const core::Env& rules) {
  const std::string why = malformed(s, rules);  // RosSim drops such states; this guards the other callers
  if (!why.empty()) throw std::runtime_error("state " + std::to_string(s.step) + " is malformed: " + why);
  if (s.achieved_path.empty()) throw std::runtime_error("state " + std::to_string(s.step) + " has no achieved path: a reset state, not a step's");
  core::StepResult r;
  r.obs = vec(s.observation);
  const Eigen::Index gd = rules.goalDim();
  r.achieved_path = Eigen::Map<const core::Matrix>(s.achieved_path.data(), gd, static_cast<Eigen::Index>(s.achieved_path.size()) / gd);
  r.terminal = s.terminal;
  r.truncated = s.truncated;
  r.absorbing = s.absorbing;
  r.reward = s.reward;
  return r;
}

std::string malformed(const gcp_msgs::State& s, const core::Env& rules) {
  const auto size = [](const std::vector<float>& v) { return std::to_string(v.size()); };
  if (static_cast<int>(s.observation.size()) != rules.obsDim())
    return "its observation has " + size(s.observation) + " values, " + rules.name() + " has " + std::to_string(rules.obsDim());
  if (static_cast<int>(s.achieved_goal.size()) != rules.goalDim())
    return "its achieved goal has " + size(s.achieved_goal) + " values, " + rules.name() + " has " + std::to_string(rules.goalDim());
  if (s.step > 0 && (s.achieved_path.empty() || s.achieved_path.size() % rules.goalDim() != 0))
    return "its achieved path has " + size(s.achieved_path) + " values, not whole goals";
  for (const auto* v : {&s.observation, &s.achieved_goal, &s.achieved_path, &s.env_goal})
    for (float x : *v)
      if (!std::isfinite(x)) return "it holds a NaN or infinite value";
  if (!std::isfinite(s.reward)) return "its reward is not finite";
  return "";
}

core::EpisodeStart toEpisodeStart(const gcp_msgs::State& s, const core::Env& rules) {
  if (static_cast<int>(s.observation.size()) != rules.obsDim() || static_cast<int>(s.achieved_goal.size()) != rules.goalDim())
    throw core::UsageError("sim_node's states have " + std::to_string(s.observation.size()) + "-D observations and " +
                           std::to_string(s.achieved_goal.size()) + "-D goals; " + rules.name() + " has " +
                           std::to_string(rules.obsDim()) + " and " + std::to_string(rules.goalDim()) +
                           ": give sim_node and agent_node the same ~env");
  return {vec(s.observation), vec(s.achieved_goal), vec(s.env_goal)};
}

core::StepResult RosSim::finish() {
  last_ = next(last_.episode, last_.step + 1);
  return toStepResult(last_, rules_);
}

core::EpisodeStart RosSim::start(gcp_msgs::Reset::Request req, gcp_msgs::Reset::Response* response) {
  gcp_msgs::Reset srv;
  srv.request = std::move(req);
  callPatiently(reset_, srv, "reset", "sim_node", patience_);
  // a sim_node that came back has new topic connections: wait for them, or its first state is lost
  if (action_pub_.getNumSubscribers() == 0 || state_sub_.getNumPublishers() == 0) connect(patience_.total_s);
  if (!srv.response.success) throw core::UsageError("sim_node refused the reset: " + srv.response.message);
  last_ = srv.response.state;
  if (response != nullptr) *response = srv.response;
  return toEpisodeStart(last_, rules_);
}

void RosSim::onState(const gcp_msgs::State& s) {
  const std::string why = malformed(s, rules_);
  if (!why.empty()) {
    ROS_WARN_THROTTLE(10, "agent_node: dropped a state for episode %u step %u: %s (a stray publisher on state?)", s.episode, s.step, why.c_str());
    return;
  }
  std::lock_guard<std::mutex> l(m_);
  states_.push_back(s);
  cv_.notify_all();
}

gcp_msgs::State RosSim::next(std::uint32_t episode, std::uint32_t step) {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point since = Clock::now();
  std::optional<Clock::time_point> stop_seen;  // a stop asked for: sim_node, stopped with the agent, gets stop_grace_s
  std::unique_lock<std::mutex> l(m_);
  for (;;) {
    while (!states_.empty()) {
      gcp_msgs::State s = std::move(states_.front());
      states_.pop_front();
      if (s.episode == episode && s.step == step) return s;
    }
    const Clock::time_point now = Clock::now();
    if (!stop_seen && patience_.stopping() != 0) stop_seen = now;
    const auto waited = [&](Clock::time_point t) { return std::chrono::duration<double>(now - t).count(); };
    const std::string lost = "sim_node sent no state for episode " + std::to_string(episode) + " step " + std::to_string(step);
    if (!ros::ok()) {
      patience_.shutdownIsAStop();  // the run stops here, where it can save
      throw core::SourceLost(lost + " before the node shut down");
    }
    if (stop_seen && waited(*stop_seen) >= patience_.stop_grace_s) {
      std::ostringstream m;
      m << lost << " within " << patience_.stop_grace_s << " s of the stop (signal " << patience_.stopping() << ")";
      throw core::SourceLost(m.str());
    }
    if (waited(since) >= patience_.state_s)
      throw core::SourceLost(lost + " within " + std::to_string(static_cast<int>(patience_.state_s)) +
                             " s (did it die or stop?)");
    cv_.wait_for(l, std::chrono::milliseconds(50), [&] { return !states_.empty(); });  // the stop flag cannot notify
  }
}

}  // namespace gcp::agent
