// OMPL planner on the shipped 2-D maps: random free queries are answered (>= 97 of 100) with plans that end at the
// final goal, never cross a wall (with or without clearance) and keep the goal spacing; the evaluation route is
// shorter than the expert graph's; planners are chosen by name; a start or goal closer to a wall than the clearance
// is still answered; bad requests are refused with a reason; the time limit holds.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <memory>

#include "gcp_core/env/grid_map.h"
#include "gcp_core/env/registry.h"
#include "gcp_core/planner/ompl_planner.h"
#include "gcp_core/util/rng.h"

using namespace gcp::core;

namespace {
Vector p2(float x, float y) { return (Vector(2) << x, y).finished(); }

/// A shipped 2-D environment and its `ompl:` settings (defaults where the YAML has none).
struct MapEnv {
  explicit MapEnv(const std::string& name) : cfg(loadEnvConfig(name)), env(makeEnv(cfg)), map(*env->gridMap()) {}
  /// The YAML's planner, with another algorithm, time limit or clearance where given.
  OmplPlanner planner(const std::string& algorithm = "", double time_limit = -1, double clearance = -1) const {
    YAML::Node ompl = YAML::Clone(cfg["ompl"]);
    if (!algorithm.empty()) ompl["algorithm"] = algorithm;
    if (time_limit >= 0) ompl["time_limit"] = time_limit;
    if (clearance >= 0) ompl["clearance"] = clearance;
    return OmplPlanner::fromYaml(ompl, map, spacing, radius);
  }
  YAML::Node cfg;
  std::unique_ptr<Env> env;
  const GridMap& map;
  double spacing = cfg["planner"]["goal_spacing"].as<double>();
  double radius = env->goalRadius();
};

/// LazyPRMstar's time limit in the tests: the snake maze's narrow corridors make it the slowest planner to find a
/// first path, and it missed the YAML's 0.5 s (and 0.2 s) now and then with two training runs on the same two cores.
/// The tests check the paths it finds, not its speed.
constexpr double kLazyLimit = 1.0;

/// Wall-free, spacing-keeping plan ending at the goal; the first goal may be one goal radius further (a resampled
/// goal already reached is dropped).
void expectValid(const GridMap& map, const Vector& from, const Vector& goal, const PlanResult& p, double spacing, double radius) {
  ASSERT_TRUE(p.ok) << p.message;
  ASSERT_GE(p.goals.cols(), 1);
  EXPECT_LT((p.goals.col(p.goals.cols() - 1) - goal).norm(), 1e-6);
  Vector prev = from;
  for (Eigen::Index k = 0; k < p.goals.cols(); ++k) {
    EXPECT_TRUE(map.segmentFree(prev[0], prev[1], p.goals(0, k), p.goals(1, k)))
        << "segment " << k << " of the plan " << from.transpose() << " -> " << goal.transpose()
        << " crosses a wall: " << prev.transpose() << " -> " << p.goals.col(k).transpose();
    EXPECT_LE((p.goals.col(k) - prev).norm(), spacing + (k == 0 ? radius : 0.0) + 1e-4);
    prev = p.goals.col(k);
  }
}

/// A uniformly drawn point that keeps the clearance from walls.
Vector freePoint(const GridMap& map, double clearance, Rng& rng) {
  for (;;) {
    const Vector p = p2(static_cast<float>(rng.uniform(0, map.width())), static_cast<float>(rng.uniform(0, map.height())));
    if (map.freeWithMargin(p[0], p[1], clearance)) return p;
  }
}

/// Plans `n` random free queries; returns how many were answered and checks every answer.
int planRandom(const MapEnv& m, const OmplPlanner& planner, int n, std::uint64_t seed, const std::string& label) {
  Rng rng(seed);
  int ok = 0;
  int searched = 0;  // queries whose start does not see the goal: the ones OMPL answers
  double total_ms = 0, max_ms = 0, searched_ms = 0;
  for (int i = 0; i < n; ++i) {
    const Vector a = freePoint(m.map, planner.options().clearance, rng), b = freePoint(m.map, planner.options().clearance, rng);
    const auto t0 = std::chrono::steady_clock::now();
    const PlanResult p = planner.plan(a, b);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    total_ms += ms;
    if (!m.map.segmentFree(a[0], a[1], b[0], b[1])) {
      ++searched;
      searched_ms += ms;
    }
    max_ms = std::max(max_ms, ms);
    if (!p.ok) {
      std::cout << "[ OMPL     ] " << label << " failed " << a.transpose() << " -> " << b.transpose() << ": " << p.message
                << "\n";
      continue;
    }
    ++ok;
    expectValid(m.map, a, b, p, m.spacing, m.radius);
  }
  std::cout << "[ OMPL     ] " << label << ": " << ok << "/" << n << " plans ok, mean " << total_ms / n << " ms, max " << max_ms
            << " ms per query; " << searched << " needed a search, mean " << (searched ? searched_ms / searched : 0.0) << " ms\n";
  return ok;
}
}  // namespace

TEST(OmplPlanner, RRTConnectAnswersRandomQueriesOnBothMaps) {
  for (const std::string name : {"dubins_hallway", "snake_maze5"}) {
    const MapEnv m(name);
    const OmplPlanner planner = m.planner("RRTConnect");
    EXPECT_GE(planRandom(m, planner, 100, 7, "RRTConnect on " + name), 97) << name;
  }
}

TEST(OmplPlanner, SelectsThePlannerByName) {
  const MapEnv m("snake_maze5");
  EXPECT_GE(planRandom(m, m.planner("PRMstar"), 20, 11, "PRMstar on snake_maze5"), 19);
  // every offered planner, and the starred spellings, plan wall-free paths (the optimising ones use the full limit);
  // LazyPRMstar, the slowest here to find a first path, gets more time (kLazyLimit)
  for (const std::string algorithm : {"RRT", "RRT*", "BIT*", "PRM", "PRM*", "LazyPRMstar"}) {
    const double limit = algorithm == "LazyPRMstar" ? kLazyLimit : 0.2;
    EXPECT_GE(planRandom(m, m.planner(algorithm, limit), 3, 13, algorithm + " on snake_maze5"), 3) << algorithm;
  }
}

TEST(OmplPlanner, TheEvaluationRouteIsShorterThanTheCorridorCentres) {
  const MapEnv m("snake_maze5");
  const Vector from = p2(1.5f, 1.5f), goal = p2(5.5f, 9.5f);
  for (const std::string algorithm : {"RRTConnect", "LazyPRMstar"}) {
    const OmplPlanner planner = m.planner(algorithm, algorithm == "LazyPRMstar" ? kLazyLimit : -1);
    constexpr int kRuns = 20;
    double total = 0, longest = 0;
    for (int run = 0; run < kRuns; ++run) {
      const PlanResult p = planner.plan(from, goal);
      ASSERT_NO_FATAL_FAILURE(expectValid(m.map, from, goal, p, m.spacing, m.radius)) << algorithm;  // no plan: no length
      double length = (p.goals.col(0) - from).norm();
      for (Eigen::Index k = 1; k < p.goals.cols(); ++k) length += (p.goals.col(k) - p.goals.col(k - 1)).norm();
      total += length;
      longest = std::max(longest, length);
    }
    std::cout << "[ OMPL     ] " << algorithm << " evaluation route: mean length " << total / kRuns << ", longest " << longest
              << "\n";
    EXPECT_LT(total / kRuns, 28.0) << algorithm;  // the expert graph's route through the corridor centres is 28 long
  }
}

TEST(OmplPlanner, NeverCrossesAWallEvenWithoutClearance) {
  // With no clearance a sampled motion check lets segments clip wall corners between samples, and a kept roadmap
  // reuses such an edge: the planner's motion check is exact against walls instead.
  const MapEnv m("snake_maze5");
  for (const std::string algorithm : {"RRTConnect", "LazyPRMstar"}) {
    EXPECT_GE(planRandom(m, m.planner(algorithm, -1, 0.0), 100, 17, algorithm + " without clearance on snake_maze5"), 97) << algorithm;
  }
}

TEST(OmplPlanner, ReadsItsYamlSection) {
  const MapEnv m("snake_maze5");
  const OmplPlanner p = m.planner();
  EXPECT_EQ(p.options().algorithm, "RRTConnect");
  EXPECT_DOUBLE_EQ(p.options().time_limit, 0.5);
  EXPECT_DOUBLE_EQ(p.options().clearance, 0.3);
  EXPECT_DOUBLE_EQ(p.options().goal_spacing, 2.0);
  const OmplPlanner q = OmplPlanner::fromYaml(YAML::Load("{goal_spacing: 1.25, seed: 3}"), m.map, m.spacing, m.radius);
  EXPECT_DOUBLE_EQ(q.options().goal_spacing, 1.25);
  EXPECT_EQ(q.options().seed, 3u);
  EXPECT_DOUBLE_EQ(OmplPlanner::fromYaml(YAML::Node(), m.map, m.spacing, m.radius).options().clearance, OmplOptions().clearance);
  try {
    OmplPlanner::fromYaml(YAML::Load("{algorithm: RRTConnect, timelimit: 1}"), m.map, m.spacing, m.radius);
    FAIL() << "an unknown key was accepted";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("ompl.timelimit"), std::string::npos) << e.what();
  }
}

TEST(OmplPlanner, AnswersForStartsAndGoalsCloserToAWallThanTheClearance) {
  const MapEnv m("snake_maze5");  // clearance 0.15
  const OmplPlanner planner = m.planner();
  const Vector hug_left = p2(1.03f, 1.5f), corner = p2(1.04f, 1.04f), far_corner = p2(5.97f, 9.96f);
  ASSERT_FALSE(m.map.freeWithMargin(hug_left[0], hug_left[1], 0.15));
  expectValid(m.map, hug_left, far_corner, planner.plan(hug_left, far_corner), m.spacing, m.radius);
  expectValid(m.map, corner, p2(5.5f, 5.5f), planner.plan(corner, p2(5.5f, 5.5f)), m.spacing, m.radius);
}

TEST(OmplPlanner, RefusesBadRequestsWithAReason) {
  const MapEnv m("snake_maze5");
  const OmplPlanner planner = m.planner();
  PlanResult p = planner.plan(p2(1.5f, 1.5f), p2(3.5f, 2.5f));  // row y in [2, 3) is wall except x in [5, 6)
  EXPECT_FALSE(p.ok);
  EXPECT_NE(p.message.find("goal (3.5, 2.5) is inside a wall"), std::string::npos) << p.message;
  p = planner.plan(p2(-1.f, 1.5f), p2(5.5f, 9.5f));
  EXPECT_FALSE(p.ok);
  EXPECT_NE(p.message.find("start (-1, 1.5) is outside the map"), std::string::npos) << p.message;
  p = planner.plan(p2(std::nanf(""), 1.5f), p2(5.5f, 9.5f));
  EXPECT_FALSE(p.ok);
  EXPECT_NE(p.message.find("not finite"), std::string::npos) << p.message;
  p = planner.plan(Vector::Zero(3), p2(5.5f, 9.5f));
  EXPECT_FALSE(p.ok);
  EXPECT_NE(p.message.find("2-D"), std::string::npos) << p.message;
  OmplOptions bad;
  bad.algorithm = "RRTfast";
  try {
    OmplPlanner(m.map, bad);
    FAIL() << "an unknown algorithm was accepted";
  } catch (const UsageError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("RRTfast"), std::string::npos) << msg;
    for (const char* name : {"RRTConnect", "PRMstar", "RRTstar", "BITstar", "LazyPRMstar"})
      EXPECT_NE(msg.find(name), std::string::npos) << msg;
  }
}

TEST(OmplPlanner, GivesUpOnAnUnreachableGoalWithinTheTimeLimit) {
  const GridMap rooms("#######\n#..#..#\n#..#..#\n#######\n", 1.0);  // two free rooms, a full wall between them
  OmplOptions o;
  o.time_limit = 0.2;
  for (const std::string algorithm : {"RRTConnect", "PRMstar"}) {
    o.algorithm = algorithm;
    const OmplPlanner planner(rooms, o);
    const auto t0 = std::chrono::steady_clock::now();
    const PlanResult p = planner.plan(p2(1.5f, 1.5f), p2(4.5f, 2.5f));
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_FALSE(p.ok);
    EXPECT_LT(s, 1.5) << algorithm;
    EXPECT_NE(p.message.find("no path found within 0.2 s by " + algorithm), std::string::npos) << p.message;
    std::cout << "[ OMPL     ] " << algorithm << " unreachable goal: gave up after " << s << " s: " << p.message << "\n";
  }
}

TEST(OmplPlanner, BatchedFirstGoalsMatchSinglePlans) {
  const MapEnv m("snake_maze5");
  const OmplPlanner planner = m.planner();
  Matrix from(2, 2), goals(2, 2);
  from << 1.5f, 2.5f, 1.5f, 1.5f;
  goals << 2.5f, 5.5f, 1.5f, 9.5f;  // the first sees its goal; the second has to wind through the maze
  const Matrix first = planner.firstGoals(from, goals);
  EXPECT_LT((first.col(0) - goals.col(0)).norm(), 1e-6);
  EXPECT_TRUE(m.map.segmentFree(from(0, 1), from(1, 1), first(0, 1), first(1, 1)));
  EXPECT_LE((first.col(1) - from.col(1)).norm(), m.spacing + m.radius + 1e-4);
}
