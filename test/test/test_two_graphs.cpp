// Two training graphs on one master at once (two_graphs.test): train.launch in namespaces s1 and s2, seeds 1 and 2.
// Both train side by side, each on its own topics and clock, and each run folder is gcp_train's for its seed.
#include <gtest/gtest.h>
#include <ros/master.h>
#include <ros/ros.h>

#include <algorithm>
#include <filesystem>
#include <set>
#include <string>

#include "gcp_core/env/registry.h"
#include "graph_watch.h"
#include "reference_run.h"

using namespace gcp;

namespace {
template <class T>
T param(const std::string& name) {
  T v{};
  if (!ros::param::get("~" + name, v)) ADD_FAILURE() << "two_graphs.test sets no ~" << name;
  return v;
}
}  // namespace

TEST(TwoGraphs, EachNamespacedRunIsGcpTrainsRunAndBothRanAtOnce) {
  ros::NodeHandle s1("s1"), s2("s2");
  test::GraphWatch w1(s1), w2(s2);  // each agent waits for its namespace's watch (listeners 1)
  ASSERT_TRUE(w1.waitDone(240)) << "s1's agent published no final status within 240 s";
  ASSERT_TRUE(w2.waitDone(240)) << "s2's agent published no final status within 240 s";
  // side by side: each graph's first state came before the other's last
  EXPECT_LT(w1.firstState(), w2.lastState());
  EXPECT_LT(w2.firstState(), w1.lastState());
  // each graph's own clock and transforms; nothing on the root ones
  ros::master::V_TopicInfo topics;
  ASSERT_TRUE(ros::master::getTopics(topics));
  std::set<std::string> names;
  for (const auto& t : topics) names.insert(t.name);
  for (const char* t : {"/s1/clock", "/s2/clock", "/s1/tf", "/s2/tf", "/s1/state", "/s2/state", "/s1/map", "/s2/map"})
    EXPECT_EQ(names.count(t), 1u) << t << " is not published";
  for (const char* t : {"/clock", "/tf", "/state"}) EXPECT_EQ(names.count(t), 0u) << t << " is published outside the namespaces";

  const auto env = core::makeEnv(core::loadEnvConfig("dubins_hallway"));
  const long steps = param<int>("steps");
  for (auto [watch, seed] : {std::pair<test::GraphWatch*, int>{&w1, 1}, {&w2, 2}}) {
    SCOPED_TRACE("namespace s" + std::to_string(seed));
    EXPECT_EQ(watch->status()->steps, static_cast<std::uint64_t>(steps));
    EXPECT_GT(watch->switches(), 0u);
    watch->expectSwitchesAtReachedGoals(*env);
    YAML::Node over;
    over["seed"] = seed;
    over["steps"] = steps;
    over["random_steps"] = param<int>("random_steps");
    over["eval_every"] = param<int>("eval_every");
    test::expectGcpTrainsRun(param<std::string>("out") + "_s" + std::to_string(seed), "dubins_hallway", "gcp2", over);
  }
}
