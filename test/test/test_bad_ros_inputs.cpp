// Bad inputs to the ROS interfaces (issue 12, item 4): sim_node's action topic and reset service, planner_node's
// plan_path and next_goals services, and the three nodes' parameters. A bad message or request is refused (a
// service answers success false with a message; an action is dropped) and changes nothing: the episode goes on
// from where it was. A bad parameter stops the node at start with exit code 2 and a FATAL line naming it.
// Prints the table of the closing note.
#include <gcp_msgs/Action.h>
#include <gcp_msgs/NextGoals.h>
#include <gcp_msgs/PlanPath.h>
#include <gcp_msgs/Reset.h>
#include <gcp_msgs/State.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <vector>

#include "sim_client.h"

namespace {
const float kNan = std::numeric_limits<float>::quiet_NaN();
const float kInf = std::numeric_limits<float>::infinity();

struct Tally {
  int tried = 0, refused = 0;
};
std::vector<std::string> order;
std::map<std::string, Tally> tally;

void count(const std::string& interface, bool refused, const std::string& what) {
  if (!tally.count(interface)) order.push_back(interface);
  ++tally[interface].tried;
  if (refused) ++tally[interface].refused;
  EXPECT_TRUE(refused) << interface << ": " << what;
}

using Sim = gcp::test::SimClient;

gcp_msgs::Reset reset(std::vector<float> start, std::vector<float> goal) {
  gcp_msgs::Reset r;
  r.request.start = std::move(start);
  r.request.goal = std::move(goal);
  EXPECT_TRUE(ros::service::call("reset", r));
  return r;
}

bool finite(const gcp_msgs::State& s) {
  for (float v : s.observation)
    if (!std::isfinite(v)) return false;
  return true;
}

/// A node started with bad parameters: exit code and what it printed.
std::pair<int, std::string> startNode(const std::string& pkg_type, const std::string& params) {
  static int n = 0;
  const std::string cmd = "timeout 60 rosrun " + pkg_type + " __name:=bad" + std::to_string(n++) + " __ns:=/bad " + params + " 2>&1";
  std::string out;
  FILE* p = popen(cmd.c_str(), "r");
  char buf[512];
  while (std::fgets(buf, sizeof buf, p) != nullptr) out += buf;
  const int status = pclose(p);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}
}  // namespace

TEST(BadRosInputs, ActionsOfTheWrongShapeOrValueAreDroppedAndTheEpisodeGoesOn) {
  ASSERT_TRUE(ros::service::waitForService("reset", ros::Duration(20)));
  Sim sim;
  ASSERT_TRUE(sim.connected());
  const auto r = reset({0.25f, 1.75f, 0.f}, {5.25f, 1.75f});
  ASSERT_TRUE(r.response.success) << r.response.message;
  const auto ep = r.response.state.episode;
  ASSERT_EQ(sim.waitFor(1, 3), 1u);
  const std::vector<std::pair<std::string, gcp_msgs::Action>> bad = [&] {
    std::vector<std::pair<std::string, gcp_msgs::Action>> v;
    auto add = [&](const std::string& what, std::uint32_t e, std::uint32_t s, std::vector<float> values) {
      gcp_msgs::Action a;
      a.episode = e;
      a.step = s;
      a.values = std::move(values);
      v.emplace_back(what, a);
    };
    add("no values", ep, 0, {});
    add("two values", ep, 0, {0.f, 0.f});
    add("1000 values", ep, 0, std::vector<float>(1000, 0.f));
    add("NaN", ep, 0, {kNan});
    add("+Inf", ep, 0, {kInf});
    add("-Inf", ep, 0, {-kInf});
    add("a step ahead", ep, 1, {0.f});
    add("a step far ahead", ep, 4000000000u, {0.f});
    add("an old episode", ep - 1, 0, {0.f});
    add("a future episode", ep + 1, 0, {0.f});
    add("episode 2^32-1", 4294967295u, 0, {0.f});
    return v;
  }();
  for (const auto& [what, a] : bad) {
    const std::size_t before = sim.count();
    sim.pub.publish(a);
    count("sim_node action topic", sim.waitFor(before + 1, 0.3, 0.1) == before, what + " stepped the simulation");
  }
  const std::size_t before = sim.count();
  sim.send(ep, 0, {0.f});  // the episode is where it was: step 0 is still the one awaited
  ASSERT_EQ(sim.waitFor(before + 1, 3), before + 1);
  EXPECT_EQ(sim.last().step, 1u);
  EXPECT_EQ(sim.last().episode, ep);
  EXPECT_TRUE(finite(sim.last()));
}

TEST(BadRosInputs, BadResetsAreRefusedAndTheEpisodeGoesOn) {
  Sim sim;
  ASSERT_TRUE(sim.connected());
  const auto good = reset({0.25f, 1.75f, 0.f}, {5.25f, 1.75f});
  ASSERT_TRUE(good.response.success);
  const auto ep = good.response.state.episode;
  const std::vector<std::pair<std::vector<float>, std::vector<float>>> bad{
      {{0.25f, 0.25f, 0.f}, {5.25f, 1.75f}},   // start in a wall
      {{-3.f, 1.75f, 0.f}, {5.25f, 1.75f}},    // start outside the map
      {{kNan, 1.75f, 0.f}, {5.25f, 1.75f}},    // NaN x
      {{0.25f, 1.75f, kNan}, {5.25f, 1.75f}},  // NaN heading
      {{0.25f, 1.75f, kInf}, {5.25f, 1.75f}},  // Inf heading
      {{0.25f, 1.75f}, {5.25f, 1.75f}},        // start too short
      {{0.25f, 1.75f, 0.f, 1.f}, {5.25f, 1.75f}},
      {{0.25f, 1.75f, 0.f}, {}},               // no goal
      {{}, {5.25f, 1.75f}},                    // no start
      {{0.25f, 1.75f, 0.f}, {5.25f}},          // goal too short
      {{0.25f, 1.75f, 0.f}, {5.25f, 1.75f, 0.f}},
      {{0.25f, 1.75f, 0.f}, {1.25f, 2.75f}},   // goal in a wall
      {{0.25f, 1.75f, 0.f}, {99.f, 99.f}},     // goal outside the map
      {{0.25f, 1.75f, 0.f}, {kNan, 1.75f}},    // NaN goal
      {{0.25f, 1.75f, 0.f}, {-kInf, 1.75f}},
  };
  for (const auto& [start, goal] : bad) {
    const auto r = reset(start, goal);
    count("sim_node reset service", !r.response.success && !r.response.message.empty(), "reset accepted: " + r.response.message);
  }
  for (const std::size_t n : {1u, 36u, 1000u}) {  // a random stream is 41 bytes
    gcp_msgs::Reset r;
    r.request.draw_state.assign(n, 7);
    ASSERT_TRUE(ros::service::call("reset", r));
    count("sim_node reset service", !r.response.success && r.response.message.find("draw_state") != std::string::npos,
          "draw_state of " + std::to_string(n) + " bytes: " + r.response.message);
  }
  for (const std::uint32_t c : {5u, 9u, 4294967295u}) {
    gcp_msgs::Reset r;
    r.request.use_eval_case = true;
    r.request.eval_case = c;
    ASSERT_TRUE(ros::service::call("reset", r));
    count("sim_node reset service", !r.response.success && r.response.message.find("out of range") != std::string::npos,
          "eval_case " + std::to_string(c) + ": " + r.response.message);
  }
  const std::size_t before = sim.count();
  sim.send(ep, 0, {0.f});  // none of them started an episode
  ASSERT_EQ(sim.waitFor(before + 1, 3), before + 1);
  EXPECT_EQ(sim.last().episode, ep);
  EXPECT_EQ(sim.last().step, 1u);
  EXPECT_TRUE(finite(sim.last()));
}

TEST(BadRosInputs, BadPlanRequestsAreRefusedWithAMessage) {
  ASSERT_TRUE(ros::service::waitForService("plan_path", ros::Duration(20)));
  const std::vector<std::pair<std::vector<float>, std::vector<float>>> bad{
      {{0.25f, 1.75f}, {1.25f, 2.75f}},  // goal in a wall
      {{1.25f, 2.75f}, {5.25f, 1.75f}},  // start in a wall
      {{0.25f, 1.75f}, {9.f, 1.75f}},    // outside the map
      {{-1e30f, 1.75f}, {5.25f, 1.75f}},
      {{kNan, 1.75f}, {5.25f, 1.75f}},
      {{0.25f, 1.75f}, {kInf, 1.75f}},
      {{}, {}},
      {{0.25f}, {5.25f}},
      {{0.25f, 1.75f, 0.f}, {5.25f, 1.75f}},
      {{0.25f, 1.75f}, {5.25f, 1.75f, 0.f}},
      {std::vector<float>(100000, 1.f), {5.25f, 1.75f}},
  };
  for (const auto& [from, to] : bad) {
    gcp_msgs::PlanPath srv;
    srv.request.achieved_goal = from;
    srv.request.final_goal = to;
    ASSERT_TRUE(ros::service::call("plan_path", srv));
    count("planner_node plan_path service", !srv.response.success && !srv.response.message.empty() && srv.response.goals.empty(),
          "plan accepted: " + srv.response.message);
  }
  struct Batch {
    std::uint32_t dim;
    std::vector<float> achieved, finals;
  };
  const std::vector<Batch> batches{
      {0, {0.25f, 1.75f}, {5.25f, 1.75f}},
      {3, {0.25f, 1.75f, 0.f}, {5.25f, 1.75f, 0.f}},
      {4294967295u, {0.25f, 1.75f}, {5.25f, 1.75f}},
      {2, {0.25f, 1.75f, 1.f}, {5.25f, 1.75f}},  // not a whole number of goals
      {2, {0.25f, 1.75f, 1.f, 1.75f}, {5.25f, 1.75f}},  // fewer final goals than queries
      {2, {0.25f, 1.75f, kNan, 1.75f}, {5.25f, 1.75f, 5.25f, 1.75f}},
      {2, {0.25f, 1.75f, 1.f, 1.75f}, {5.25f, 1.75f, 1.25f, 2.75f}},  // one final goal in a wall
      {2, {0.25f, 1.75f}, {kInf, 1.75f}},
  };
  for (const auto& b : batches) {
    gcp_msgs::NextGoals srv;
    srv.request.goal_dim = b.dim;
    srv.request.achieved_goals = b.achieved;
    srv.request.final_goals = b.finals;
    ASSERT_TRUE(ros::service::call("next_goals", srv));
    count("planner_node next_goals service", !srv.response.success && !srv.response.message.empty(), "batch accepted: " + srv.response.message);
  }
  gcp_msgs::PlanPath ok;  // and it still plans
  ok.request.achieved_goal = {0.25f, 1.75f};
  ok.request.final_goal = {3.75f, 2.6f};
  ASSERT_TRUE(ros::service::call("plan_path", ok));
  EXPECT_TRUE(ok.response.success) << ok.response.message;
}

TEST(BadRosInputs, NodesStartedWithBadParametersStopWithExitCode2AndSayWhich) {
  const std::string run = std::filesystem::temp_directory_path() / ("gcp_bad_params_" + std::to_string(::getpid()));
  std::vector<std::tuple<std::string, std::string, std::string>> cases{
      {"gcp_sim sim_node", "_seed:=abc", "~seed has the wrong type"},
      {"gcp_sim sim_node", "_seed:=-1", "~seed must be >= 0"},
      {"gcp_sim sim_node", "_rate:=fast", "~rate has the wrong type"},
      {"gcp_sim sim_node", "_mode:=realtime _rate:=0", "~rate must be positive"},
      {"gcp_sim sim_node", "_mode:=realtime _speed:=0", "~speed must be a positive number"},
      {"gcp_sim sim_node", "_mode:=fast", "~mode must be lockstep or realtime"},
      {"gcp_sim sim_node", "_env:=nope", "unknown environment 'nope'"},
      {"gcp_sim sim_node", "_env:=5", "~env has the wrong type"},
      {"gcp_sim sim_node", "_dt:=-1", "~dt must be positive"},
      {"gcp_sim sim_node", "_frame_id:=3", "~frame_id has the wrong type"},
      {"gcp_planner planner_node", "_env:=nope", "unknown environment 'nope'"},
      {"gcp_planner planner_node", "_planner_type:=nope", "unknown planner 'nope'"},
      {"gcp_planner planner_node", "_env:=gc_cartpole _planner_type:=graph", "needs a 2-D map"},
      {"gcp_planner planner_node", "_env:=true", "~env has the wrong type"},
      {"gcp_agent agent_node", "_mode:=fly", "~mode must be train or execute"},
      {"gcp_agent agent_node", "_mode:=train _planner:=remote", "~planner must be service or local"},
      {"gcp_agent agent_node", "_mode:=train", "~out is required in train mode"},
      {"gcp_agent agent_node", "_mode:=train _out:=" + run + " _steps:=abc", "~steps: config.steps has the wrong type"},
      {"gcp_agent agent_node", "_mode:=train _out:=" + run + " _steps:=-4", "steps must be >= 1"},
      {"gcp_agent agent_node", "_mode:=train _out:=" + run + " _sac/gamma:=2", "sac.gamma must be in (0, 1)"},
      {"gcp_agent agent_node", "_mode:=train _out:=" + run + " _sac/tau:=5", "sac.tau must be in (0, 1]"},
      {"gcp_agent agent_node", "_mode:=train _out:=" + run + " _agent:=dqn", "unknown agent 'dqn'"},
      {"gcp_agent agent_node", "_mode:=train _out:=" + run + " _env:=nope", "unknown environment 'nope'"},
      {"gcp_agent agent_node", "_mode:=train _out:=" + run + " _config:=/nonexistent.yaml", "cannot read YAML file /nonexistent.yaml"},
      {"gcp_agent agent_node", "_mode:=train _out:=" + run + " _resume:=maybe", "~resume must be true, false or auto"},
      {"gcp_agent agent_node", "_mode:=train _out:=" + run + " _force:=maybe", "~force has the wrong type"},
      {"gcp_agent agent_node", "_mode:=train _out:=" + run + " _overlap_her:=sometimes", "~overlap_her must be auto, on or off"},
      {"gcp_agent agent_node", "_mode:=train _out:=" + run + " _call_timeout:=-1", "must be > 0 seconds"},
      {"gcp_agent agent_node", "_mode:=train _out:=" + run + " _stop_grace:=0", "~stop_grace must be > 0 seconds"},
      {"gcp_agent agent_node", "_mode:=train _out:=" + run + " _listeners:=many", "~listeners has the wrong type"},
      {"gcp_agent agent_node", "_mode:=train _out:=" + run + " _resume:=true", "has no config.yaml"},
      {"gcp_agent agent_node", "_mode:=execute", "~run is required in execute mode"},
      {"gcp_agent agent_node", "_mode:=execute _run:=/nonexistent", "/nonexistent has no config.yaml"},
      {"gcp_agent agent_node", "_mode:=execute _run:=5", "~run has the wrong type"},
  };
  if (const char* trained = std::getenv("GCP_TEST_RUN")) {  // a Dubins run (scripts/test trains it): nodes serving it
    const std::string r(trained);
    cases.insert(cases.end(), {
        {"gcp_agent agent_node", "_mode:=execute _run:=" + r + " _env:=snake_maze5", "was trained on dubins_hallway"},
        {"gcp_sim sim_node", "_run:=" + r + " _env:=snake_maze5", "was trained on dubins_hallway, not snake_maze5"},
        {"gcp_planner planner_node", "_run:=" + r + " _env:=gc_cartpole", "was trained on dubins_hallway, not gc_cartpole"},
    });
  }
  cases.push_back({"gcp_sim sim_node", "_run:=/nonexistent", "/nonexistent/config.yaml not found"});
  cases.push_back({"gcp_sim sim_node", "_config:=/nonexistent.yaml", "cannot read YAML file /nonexistent.yaml"});
  for (const auto& [node, params, expect] : cases) {
    const auto [code, out] = startNode(node, params);
    const bool said = out.find(expect) != std::string::npos;
    count(node.substr(node.find(' ') + 1) + " parameters", code == 2 && said,
          node + " " + params + ": exit " + std::to_string(code) + ", expected 2 and '" + expect + "':\n" + out);
  }
  EXPECT_FALSE(std::filesystem::exists(run)) << "a refused start wrote " << run;
}

TEST(BadRosInputs, Table) {
  std::cout << "\n| interface | bad inputs tried | refused with a message, nothing changed |\n|---|---|---|\n";
  int tried = 0, refused = 0;
  for (const auto& i : order) {
    std::cout << "| " << i << " | " << tally[i].tried << " | " << tally[i].refused << " |\n";
    tried += tally[i].tried;
    refused += tally[i].refused;
  }
  std::cout << "| all | " << tried << " | " << refused << " |\n";
  EXPECT_GE(tried, 70);
}
