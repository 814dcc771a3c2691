// sim_node: an environment of gcp_core behind topics.
//   ~env (string, dubins_hallway)   environment by name
//   ~config (string)                overrides file whose env_config changes the environment (gcp_train --config's)
//   ~run (string)                   a run folder: the environment its config.yaml holds (~env, if given, must match)
//   ~mode (string, lockstep)        lockstep: each valid action is answered by exactly one state;
//                                   realtime: steps at ~rate Hz with the latest action, from an episode's first
//                                   action to its end (a step that comes before the agent's next action holds the
//                                   previous one, counted in the log)
//   ~speed (double, 1)              realtime: simulated seconds per wall second (steps at speed / dt Hz)
//   ~rate (double)                  realtime: steps per second instead (default speed / dt)
//   ~seed (int, 0)                  seed of the training draws of resets without draw_state (agent_node hands its
//                                   own stream with each reset, so this serves other clients only)
//   ~dt (double)                    simulated seconds per step, published on /clock (default: the environment's)
//   ~frame_id (string, map)         fixed frame (REP 105)
//   ~child_frame_id (string, base_link)  the agent's frame
//   ~publish_clock (bool, true)     publish the simulated time on /clock (the launch files set /use_sim_time with it)
// Topics: state (gcp_msgs/State, out), action (gcp_msgs/Action, in), /clock, tf map -> base_link, map
// (nav_msgs/OccupancyGrid, latched: the walls of grid-map environments), markers (visualization_msgs/MarkerArray:
// the final goal, and the agent as an arrow in its own frame). Service: reset (gcp_msgs/Reset). Time advances by dt
// with every step and every reset, so no two transforms of base_link share a stamp.
#include <gcp_msgs/Action.h>
#include <gcp_msgs/Reset.h>
#include <gcp_msgs/State.h>
#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <tf2_ros/transform_broadcaster.h>
#include <visualization_msgs/MarkerArray.h>

#include <cmath>
#include <mutex>

#include "gcp_core/env/grid_map.h"
#include "gcp_core/env/registry.h"
#include "gcp_core/train/train_config.h"
#include "gcp_core/util/run_rngs.h"
#include "gcp_core/util/strict_param.h"

namespace gcp::sim {

/// ROS wrapper of a gcp_core environment; all simulation is the core's.
class SimRos {
 public:
  SimRos(ros::NodeHandle& nh, ros::NodeHandle& pnh) {
    const std::string run = core::strictParam<std::string>(pnh, "run", "");
    const std::string env_name = core::strictParam<std::string>(pnh, "env", run.empty() ? "dubins_hallway" : "");
    const std::string config = core::strictParam<std::string>(pnh, "config", "");
    const std::string mode = core::strictParam<std::string>(pnh, "mode", "lockstep");
    frame_ = core::strictParam<std::string>(pnh, "frame_id", "map");
    child_frame_ = core::strictParam<std::string>(pnh, "child_frame_id", "base_link");
    publish_clock_ = core::strictParam(pnh, "publish_clock", true);
    if (frame_.empty() || child_frame_.empty() || frame_ == child_frame_)
      throw core::UsageError("~frame_id and ~child_frame_id must be two different non-empty frame names");
    const int seed = core::strictParam(pnh, "seed", 0);
    const double speed = core::strictParam(pnh, "speed", 1.0);
    if (mode != "lockstep" && mode != "realtime") throw core::UsageError("~mode must be lockstep or realtime, got '" + mode + "'");
    if (seed < 0) throw core::UsageError("~seed must be >= 0");
    if (!(speed > 0) || !std::isfinite(speed)) throw core::UsageError("~speed must be a positive number (1: real time)");
    realtime_ = mode == "realtime";
    env_ = core::makeEnv(core::environmentOf(env_name, config, run));
    dt_ = core::strictParam(pnh, "dt", env_->stepSeconds());
    if (!(dt_ > 0)) throw core::UsageError("~dt must be positive");
    const double rate = core::strictParam(pnh, "rate", speed / env_->stepSeconds());
    if (!(rate > 0) || !std::isfinite(rate)) throw core::UsageError("~rate must be positive");
    rng_ = core::RunRngs(static_cast<std::uint64_t>(seed)).env;
    state_pub_ = nh.advertise<gcp_msgs::State>("state", 10);
    if (publish_clock_) {
      // latched, and valid from the start: a node that joins between two lock-step states (rosbag record waits for
      // a valid time before it subscribes) has the current time at once
      clock_pub_ = nh.advertise<rosgraph_msgs::Clock>("/clock", 10, true);
      publishClock();
    }
    marker_pub_ = nh.advertise<visualization_msgs::MarkerArray>("markers", 1, true);
    if (const core::GridMap* map = env_->gridMap()) {
      map_pub_ = nh.advertise<nav_msgs::OccupancyGrid>("map", 1, true);
      map_pub_.publish(occupancyGrid(*map));
    }
    action_sub_ = nh.subscribe("action", 10, &SimRos::onAction, this, ros::TransportHints().tcpNoDelay());
    reset_srv_ = nh.advertiseService("reset", &SimRos::onReset, this);
    if (realtime_) timer_ = nh.createWallTimer(ros::WallDuration(1.0 / rate), [this](const ros::WallTimerEvent&) { tick(); });
    if (realtime_) ROS_INFO("sim_node: %s in realtime mode, %.4g steps/s (%.4g x real time)", env_->name().c_str(), rate, rate * dt_);
    else ROS_INFO("sim_node: %s in lockstep mode (call reset to start an episode)", env_->name().c_str());
  }

 private:
  bool onReset(gcp_msgs::Reset::Request& req, gcp_msgs::Reset::Response& res) {
    std::lock_guard<std::mutex> lock(mutex_);
    try {
      if (req.use_eval_case) {
        const auto cases = env_->evalCases();
        if (req.eval_case >= cases.size())
          throw core::UsageError("eval_case " + std::to_string(req.eval_case) + " out of range: the set has " + std::to_string(cases.size()) + " cases");
        env_->resetTo(cases[req.eval_case].start, cases[req.eval_case].goal);
      } else if (!req.start.empty() || !req.goal.empty()) {
        env_->resetTo(Eigen::Map<const core::Vector>(req.start.data(), static_cast<Eigen::Index>(req.start.size())),
                      Eigen::Map<const core::Vector>(req.goal.data(), static_cast<Eigen::Index>(req.goal.size())));
      } else if (!req.draw_state.empty()) {  // the trainer's stream: a resumed or restarted agent draws on where it was
        core::Rng draw;
        draw.setBytes(std::string(req.draw_state.begin(), req.draw_state.end()), "reset's draw_state");
        env_->reset(draw);
        const std::string after = draw.bytes();
        res.draw_state.assign(after.begin(), after.end());
      } else {
        env_->reset(rng_);
      }
    } catch (const core::UsageError& e) {
      res.success = false;
      res.message = e.what();
      ROS_WARN("sim_node: reset refused: %s", e.what());
      return true;
    }
    if (held_ > 0) ROS_WARN("sim_node: episode %u: %u of %u steps held the previous action (the agent was late)", episode_, held_, step_);
    ++episode_;
    step_ = 0;
    done_ = false;
    acted_ = false;
    held_ = 0;
    last_action_ = core::Vector::Zero(env_->actionDim());
    res.state = publish(nullptr);
    res.success = true;
    publishMarkers();
    return true;
  }

  void onAction(const gcp_msgs::Action& a) {
    std::lock_guard<std::mutex> lock(mutex_);
    const std::string why = check(a);
    if (!why.empty()) {
      ROS_WARN("sim_node: action rejected: %s", why.c_str());
      return;
    }
    last_action_ = Eigen::Map<const core::Vector>(a.values.data(), env_->actionDim());
    acted_ = true;  // realtime: the episode's clock starts with its first action
    action_step_ = a.step;
    if (!realtime_) stepOnce();
  }

  /// Why an action may not step the simulation, or "" if it may.
  std::string check(const gcp_msgs::Action& a) const {
    if (episode_ == 0) return "no episode yet: call the reset service first";
    if (static_cast<int>(a.values.size()) != env_->actionDim())
      return "action has " + std::to_string(a.values.size()) + " values, " + env_->name() + " expects " + std::to_string(env_->actionDim());
    for (float v : a.values)
      if (!std::isfinite(v)) return "action holds a NaN or Inf";
    if (a.episode != episode_ || (!realtime_ && a.step != step_))
      return "stale action for episode " + std::to_string(a.episode) + " step " + std::to_string(a.step) + "; the current state is episode " +
             std::to_string(episode_) + " step " + std::to_string(step_);
    if (done_) return "episode " + std::to_string(episode_) + " has ended: call reset";
    return "";
  }

  void tick() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (episode_ == 0 || done_ || !acted_) return;
    if (action_step_ != step_) ++held_;  // no action for this state yet: the previous one again
    stepOnce();
  }

  void stepOnce() {
    const core::StepResult r = env_->step(last_action_);
    ++step_;
    done_ = r.terminal || r.truncated;
    publish(&r);
  }

  gcp_msgs::State publish(const core::StepResult* r) {
    sim_time_ += ros::Duration(dt_);
    publishClock();
    gcp_msgs::State s;
    s.header.stamp = sim_time_;
    s.header.frame_id = frame_;
    s.episode = episode_;
    s.step = step_;
    const core::Vector obs = env_->observation(), ag = env_->achievedGoal();
    s.observation.assign(obs.data(), obs.data() + obs.size());
    s.achieved_goal.assign(ag.data(), ag.data() + ag.size());
    s.env_goal.assign(env_->envGoal().data(), env_->envGoal().data() + env_->envGoal().size());
    if (r != nullptr) {
      s.terminal = r->terminal;
      s.truncated = r->truncated;
      s.absorbing = r->absorbing;
      s.reward = r->reward;
      s.achieved_path.assign(r->achieved_path.data(), r->achieved_path.data() + r->achieved_path.size());
    }
    state_pub_.publish(s);
    const Eigen::Vector4d pose = env_->agentPose();
    geometry_msgs::TransformStamped tf;
    tf.header.stamp = sim_time_;
    tf.header.frame_id = frame_;
    tf.child_frame_id = child_frame_;
    tf.transform.translation.x = pose[0];
    tf.transform.translation.y = pose[1];
    tf.transform.translation.z = pose[2];
    tf.transform.rotation.z = std::sin(pose[3] / 2);
    tf.transform.rotation.w = std::cos(pose[3] / 2);
    tf_.sendTransform(tf);
    return s;
  }

  void publishClock() {
    if (!publish_clock_) return;
    rosgraph_msgs::Clock clock;
    clock.clock = sim_time_;
    clock_pub_.publish(clock);
  }

  /// The walls as a map: one cell per grid cell, 100 for a wall and 0 for free, row 0 at the map frame's origin.
  nav_msgs::OccupancyGrid occupancyGrid(const core::GridMap& map) const {
    nav_msgs::OccupancyGrid g;
    g.header.frame_id = frame_;
    g.info.resolution = static_cast<float>(map.cellSize());
    g.info.width = static_cast<std::uint32_t>(map.cols());
    g.info.height = static_cast<std::uint32_t>(map.rows());
    g.info.origin.orientation.w = 1.0;
    g.data.resize(static_cast<std::size_t>(map.cols()) * static_cast<std::size_t>(map.rows()));
    for (int cy = 0; cy < map.rows(); ++cy)
      for (int cx = 0; cx < map.cols(); ++cx)
        g.data[static_cast<std::size_t>(cy) * static_cast<std::size_t>(map.cols()) + static_cast<std::size_t>(cx)] = map.wallCell(cx, cy) ? 100 : 0;
    return g;
  }

  void publishMarkers() {
    visualization_msgs::MarkerArray arr;
    visualization_msgs::Marker goal;
    goal.header.frame_id = frame_;
    goal.header.stamp = sim_time_;
    goal.ns = "goal";
    goal.type = visualization_msgs::Marker::SPHERE;
    goal.pose.position.x = env_->envGoal()[0];
    goal.pose.position.y = env_->envGoal().size() > 1 ? env_->envGoal()[1] : 0.0;
    goal.pose.orientation.w = 1.0;
    goal.scale.x = goal.scale.y = goal.scale.z = 2 * env_->goalRadius();
    goal.color.r = 1.0f;
    goal.color.a = 1.0f;
    arr.markers.push_back(goal);
    visualization_msgs::Marker agent;  // drawn in the agent's frame, so rviz moves it with each transform
    agent.header.frame_id = child_frame_;
    agent.header.stamp = sim_time_;
    agent.ns = "agent";
    agent.type = visualization_msgs::Marker::ARROW;
    agent.frame_locked = true;
    agent.pose.orientation.w = 1.0;
    agent.scale.x = 0.35;
    agent.scale.y = agent.scale.z = 0.12;
    agent.color.r = 0.2f;
    agent.color.g = 0.5f;
    agent.color.b = 1.0f;
    agent.color.a = 1.0f;
    arr.markers.push_back(agent);
    marker_pub_.publish(arr);
  }

  std::unique_ptr<core::Env> env_;
  core::Rng rng_;
  std::string frame_, child_frame_;
  double dt_ = 0.1;
  bool realtime_ = false, done_ = false, publish_clock_ = true, acted_ = false;
  std::uint32_t episode_ = 0, step_ = 0, action_step_ = 0, held_ = 0;
  core::Vector last_action_;
  ros::Time sim_time_{0, 1};  // valid (non-zero) before the first step
  std::mutex mutex_;
  ros::Publisher state_pub_, clock_pub_, marker_pub_, map_pub_;
  ros::Subscriber action_sub_;
  ros::ServiceServer reset_srv_;
  ros::WallTimer timer_;
  tf2_ros::TransformBroadcaster tf_;
};

}  // namespace gcp::sim

int main(int argc, char** argv) {
  ros::init(argc, argv, "sim_node");
  ros::NodeHandle nh, pnh("~");
  try {
    gcp::sim::SimRos node(nh, pnh);
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL("sim_node: %s", e.what());
    return 2;
  }
  return 0;
}
