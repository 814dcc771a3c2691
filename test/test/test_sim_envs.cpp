// sim_node on each MuJoCo-era environment: the state it publishes for an evaluation case and a few actions
// is the in-process environment's, value for value; planner_node answers with the OMPL planner.
#include <gcp_msgs/Action.h>
#include <gcp_msgs/PlanPath.h>
#include <gcp_msgs/Reset.h>
#include <gcp_msgs/State.h>
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <mutex>

#include "gcp_core/env/grid_map.h"
#include "gcp_core/env/registry.h"

using namespace gcp;

namespace {
/// Reset `ns`/sim to evaluation case 0, send up to `steps` fixed actions (fewer if the episode ends), and compare
/// every state with the core env.
void checkSim(const std::string& ns, int steps) {
  ros::NodeHandle nh(ns);
  ASSERT_TRUE(ros::service::waitForService(ns + "/reset", ros::Duration(30))) << ns;
  std::mutex m;
  std::vector<gcp_msgs::State> states;
  ros::Subscriber sub = nh.subscribe<gcp_msgs::State>("state", 100, [&](const gcp_msgs::StateConstPtr& s) {
    std::lock_guard<std::mutex> l(m);
    states.push_back(*s);
  });
  ros::Publisher pub = nh.advertise<gcp_msgs::Action>("action", 10);
  for (int i = 0; i < 200 && (pub.getNumSubscribers() == 0 || sub.getNumPublishers() == 0); ++i) ros::WallDuration(0.05).sleep();
  ASSERT_GT(pub.getNumSubscribers(), 0u) << ns;

  auto env = core::makeEnv(core::loadEnvConfig(ns));
  const core::EvalCase c = env->evalCases()[0];
  env->resetTo(c.start, c.goal);
  gcp_msgs::Reset reset;
  reset.request.use_eval_case = true;
  reset.request.eval_case = 0;
  ASSERT_TRUE(ros::service::call(ns + "/reset", reset)) << ns;
  ASSERT_TRUE(reset.response.success) << reset.response.message;
  ASSERT_EQ(static_cast<int>(reset.response.state.observation.size()), env->obsDim()) << ns;
  ASSERT_EQ(static_cast<int>(reset.response.state.achieved_goal.size()), env->goalDim()) << ns;
  for (int t = 0; t < steps; ++t) {
    gcp_msgs::Action a;
    a.episode = reset.response.state.episode;
    a.step = static_cast<std::uint32_t>(t);
    a.values.assign(env->actionDim(), 0.f);
    for (int k = 0; k < env->actionDim(); ++k) a.values[k] = (k % 2 ? -0.5f : 0.7f) * (t % 3 == 0 ? 1.f : -1.f);
    pub.publish(a);
    // the answer is the state of this episode with step t + 1; the state the reset published can still be on
    // its way when the first action goes out, so "any new message" is not enough
    auto answer = [&]() -> const gcp_msgs::State* {
      for (auto it = states.rbegin(); it != states.rend(); ++it)
        if (it->episode == a.episode && it->step == static_cast<std::uint32_t>(t + 1)) return &*it;
      return nullptr;
    };
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(5);
    for (;;) {
      {
        std::lock_guard<std::mutex> l(m);
        if (answer() != nullptr) break;
      }
      ASSERT_LT(ros::WallTime::now(), end) << ns << ": no state for step " << t;
      ros::WallDuration(0.002).sleep();
    }
    const core::StepResult r = env->step(Eigen::Map<const core::Vector>(a.values.data(), env->actionDim()));
    std::lock_guard<std::mutex> l(m);
    const gcp_msgs::State& s = *answer();
    ASSERT_EQ(s.step, static_cast<std::uint32_t>(t + 1));
    ASSERT_EQ(s.observation.size(), static_cast<std::size_t>(r.obs.size()));
    for (Eigen::Index i = 0; i < r.obs.size(); ++i) ASSERT_EQ(s.observation[i], r.obs[i]) << ns << " step " << t << " value " << i;
    ASSERT_EQ(s.reward, r.reward);
    ASSERT_EQ(s.terminal, r.terminal);
    // /clock advances by the environment's own step time (0.01 s for the maze, 0.02 cart-pole, 0.015 humanoid)
    EXPECT_NEAR((s.header.stamp - reset.response.state.header.stamp).toSec(), (t + 1) * env->stepSeconds(), 1e-6) << ns;
    if (r.terminal || r.truncated) return;  // the sim takes no action after an episode's end
  }
}
}  // namespace

TEST(SimEnvs, SnakeMaze5MatchesTheCore) { checkSim("snake_maze5", 20); }
TEST(SimEnvs, GcCartpoleMatchesTheCore) { checkSim("gc_cartpole", 20); }
TEST(SimEnvs, GcHumanoidWalkMatchesTheCore) { checkSim("gc_humanoid_walk", 20); }

TEST(SimEnvs, PlannerNodeAnswersWithOmplOnSnakeMaze5) {
  ASSERT_TRUE(ros::service::waitForService("snake_maze5/plan_path", ros::Duration(30)));
  const YAML::Node cfg = core::loadEnvConfig("snake_maze5");
  auto env = core::makeEnv(cfg);
  const core::GridMap& map = *env->gridMap();
  gcp_msgs::PlanPath srv;
  srv.request.achieved_goal = {1.5f, 1.5f};
  srv.request.final_goal = {5.5f, 9.5f};
  ASSERT_TRUE(ros::service::call("snake_maze5/plan_path", srv));
  ASSERT_TRUE(srv.response.success) << srv.response.message;
  const auto& g = srv.response.goals;
  ASSERT_GE(g.size(), 4u);
  ASSERT_EQ(g.size() % 2, 0u);
  float px = 1.5f, py = 1.5f;
  for (std::size_t k = 0; k < g.size(); k += 2) {
    EXPECT_TRUE(map.segmentFree(px, py, g[k], g[k + 1])) << "segment to goal " << k / 2 << " crosses a wall";
    px = g[k];
    py = g[k + 1];
  }
  EXPECT_FLOAT_EQ(px, 5.5f);
  EXPECT_FLOAT_EQ(py, 9.5f);
  srv.request.final_goal = {3.5f, 4.5f};  // inside the wall between the second and third corridors
  ASSERT_TRUE(ros::service::call("snake_maze5/plan_path", srv));
  EXPECT_FALSE(srv.response.success);
  EXPECT_NE(srv.response.message.find("wall"), std::string::npos) << srv.response.message;
}
