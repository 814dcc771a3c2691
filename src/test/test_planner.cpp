// Graph planner: plans end at the final goal, never cross a wall, keep the goal spacing, answer for any
// free start and goal (HER asks about arbitrary achieved positions), and refuse bad requests with a reason.
#include <gtest/gtest.h>

#include <cstdio>
#include <sstream>

#include "dubins_fixture.h"
#include "gcp_core/env/registry.h"
#include "gcp_core/planner/graph_planner.h"
#include "gcp_core/replay/episode_buffer.h"

using namespace gcp::core;

namespace {
struct Fixture : test::DubinsFixture {
  double spacing = cfg["planner"]["goal_spacing"].as<double>();
};
Vector p2(float x, float y) { return (Vector(2) << x, y).finished(); }

void expectValid(const GridMap& map, const Vector& from, const Vector& goal, const PlanResult& p, double spacing,
                 double radius = 0.1) {
  ASSERT_TRUE(p.ok) << p.message;
  ASSERT_GE(p.goals.cols(), 1);
  EXPECT_LT((p.goals.col(p.goals.cols() - 1) - goal).norm(), 1e-5);
  Vector prev = from;
  for (Eigen::Index k = 0; k < p.goals.cols(); ++k) {
    EXPECT_TRUE(map.segmentFree(prev[0], prev[1], p.goals(0, k), p.goals(1, k)))
        << "segment " << k << " of the plan " << from.transpose() << " -> " << goal.transpose() << " crosses a wall: " << prev.transpose()
        << " -> " << p.goals.col(k).transpose();
    // the first goal may sit one goal radius further: a resampled point already reached is dropped
    EXPECT_LE((p.goals.col(k) - prev).norm(), spacing + (k == 0 ? radius : 0.0) + 1e-4);
    prev = p.goals.col(k);
  }
}
}  // namespace

TEST(GraphPlanner, EvaluationPlansGoThroughTheJunctions) {
  Fixture f;
  const PlanResult p = f.planner->plan(f.at(1.5f, 3.5f), f.at(7.5f, 5.2f));
  ASSERT_TRUE(p.ok) << p.message;
  Matrix expect(2, 4);
  expect << 3.5f, 5.5f, 7.5f, 7.5f, 3.5f, 3.5f, 3.5f, 5.2f;
  expect *= f.cell;
  EXPECT_LT((p.goals - expect).norm(), 1e-5) << p.goals;
  for (const auto& c : f.env.evalCases()) expectValid(f.env.map(), c.start.head(2), c.goal, f.planner->plan(c.start.head(2), c.goal), f.spacing);
}

TEST(GraphPlanner, AnswersForRandomFreeStartsAndGoals) {
  Fixture f;
  Rng rng(1);
  int n = 0;
  while (n < 500) {
    const Vector a = f.at(static_cast<float>(rng.uniform(0, 12)), static_cast<float>(rng.uniform(0, 7)));
    const Vector b = f.at(static_cast<float>(rng.uniform(0, 12)), static_cast<float>(rng.uniform(0, 7)));
    if (!f.env.map().free(a[0], a[1]) || !f.env.map().free(b[0], b[1])) continue;
    expectValid(f.env.map(), a, b, f.planner->plan(a, b), f.spacing);
    ++n;
  }
}

TEST(GraphPlanner, DropsGoalsAlreadyReachedAndOvershootsNothing) {
  Fixture f;
  // standing on junction A (within the goal radius): the plan starts with the next goal
  const Vector near_a = f.at(3.5f, 3.5f) - p2(0.05f, 0.f);  // 0.05 from the junction's centre
  const PlanResult p = f.planner->plan(near_a, f.at(3.5f, 5.2f));
  ASSERT_TRUE(p.ok);
  ASSERT_EQ(p.goals.cols(), 1);
  EXPECT_LT((p.goals.col(0) - f.at(3.5f, 5.2f)).norm(), 1e-5);
  // at the final goal itself the plan is just the final goal
  const PlanResult q = f.planner->plan(f.at(3.5f, 5.2f), f.at(3.5f, 5.2f));
  ASSERT_TRUE(q.ok);
  EXPECT_EQ(q.goals.cols(), 1);
}

TEST(GraphPlanner, RefusesBadRequestsWithAReason) {
  Fixture f;
  PlanResult p = f.planner->plan(f.at(1.5f, 3.5f), f.at(2.5f, 5.5f));
  EXPECT_FALSE(p.ok);
  std::ostringstream wall;
  wall << "goal (" << 2.5f * f.cell << ", " << 5.5f * f.cell << ") is inside a wall";
  EXPECT_NE(p.message.find(wall.str()), std::string::npos) << p.message;
  p = f.planner->plan(f.at(1.5f, 3.5f), f.at(20.f, 3.5f));
  EXPECT_FALSE(p.ok);
  EXPECT_NE(p.message.find("outside the map"), std::string::npos) << p.message;
  p = f.planner->plan(f.at(0.5f, 0.5f), f.at(3.5f, 5.2f));
  EXPECT_FALSE(p.ok);
  EXPECT_NE(p.message.find("start"), std::string::npos) << p.message;
  p = f.planner->plan(p2(std::nanf(""), 3.5f), f.at(3.5f, 5.2f));
  EXPECT_FALSE(p.ok);
  EXPECT_NE(p.message.find("not finite"), std::string::npos);
  p = f.planner->plan(Vector::Zero(3), f.at(3.5f, 5.2f));
  EXPECT_FALSE(p.ok);
  EXPECT_NE(p.message.find("2-D"), std::string::npos);
}

TEST(GraphPlanner, BatchedFirstGoalsMatchSinglePlans) {
  Fixture f;
  Matrix from(2, 3), goals(2, 3);
  from << 1.5f, 3.45f, 9.0f, 3.5f, 3.5f, 3.5f;
  goals << 7.5f, 3.5f, 3.5f, 1.8f, 5.2f, 1.8f;
  from *= f.cell;
  goals *= f.cell;
  const Matrix first = f.planner->firstGoals(from, goals);
  for (int i = 0; i < 3; ++i) EXPECT_LT((first.col(i) - f.planner->plan(from.col(i), goals.col(i)).goals.col(0)).norm(), 1e-6);
  goals(1, 2) = 6.5f * f.cell;  // cell (3.5, 6.5) is in the top wall
  EXPECT_THROW(f.planner->firstGoals(from, goals), std::runtime_error);
}

TEST(GraphPlanner, RefusesAGraphEdgeThroughAWall) {
  const GridMap map("####\n#..#\n####\n", 1.0);
  Matrix nodes(2, 2);
  nodes << 1.5f, 2.5f, 1.5f, 1.5f;
  EXPECT_NO_THROW(GraphPlanner(map, nodes, {{0, 1}}, 1.0, 0.1));
  nodes(1, 1) = 2.5f;  // node 1 in the top wall
  EXPECT_THROW(GraphPlanner(map, nodes, {{0, 1}}, 1.0, 0.1), UsageError);
}

TEST(GridMap, SegmentTraversalIsExact) {
  const GridMap map("#####\n#...#\n#.#.#\n#...#\n#####\n", 1.0);
  EXPECT_TRUE(map.segmentFree(1.5, 1.5, 3.5, 1.5));
  EXPECT_FALSE(map.segmentFree(1.5, 1.5, 3.5, 3.5));   // through the centre block
  EXPECT_FALSE(map.segmentFree(1.5, 1.9, 3.5, 2.1));   // grazes the centre block
  EXPECT_TRUE(map.segmentFree(1.1, 1.5, 1.9, 3.5));
  EXPECT_FALSE(map.segmentFree(1.99, 1.5, 2.01, 3.5)); // clips the wall cell (2, 2)
  EXPECT_FALSE(map.segmentFree(1.5, 1.5, 1.5, 4.5));   // ends in the border
}

TEST(GridMap, NearestFreePullsAPointJustInsideAWallOutAndLeavesTheRestAlone) {
  const GridMap map("#####\n#...#\n#.#.#\n#...#\n#####\n", 1.0);
  auto at = [&](double x, double y, double max_d) { return map.nearestFree(x, y, max_d); };
  EXPECT_FLOAT_EQ(at(1.5, 1.5, 0.25)[0], 1.5f);  // free: unchanged
  EXPECT_FLOAT_EQ(at(1.5, 1.5, 0.25)[1], 1.5f);
  Vector p = at(2.007, 2.5, 0.25);  // 0.007 into the centre block from the west
  EXPECT_TRUE(map.free(p[0], p[1]));
  EXPECT_NEAR(p[0], 2.0f, 1e-3);
  EXPECT_FLOAT_EQ(p[1], 2.5f);
  p = at(1.5, 0.9, 0.25);  // 0.1 into the bottom border
  EXPECT_TRUE(map.free(p[0], p[1]));
  EXPECT_NEAR(p[1], 1.0f, 1e-3);
  p = at(2.1, 2.05, 0.25);  // in the centre block, nearest to the cell below it
  EXPECT_TRUE(map.free(p[0], p[1]));
  EXPECT_FLOAT_EQ(p[0], 2.1f);
  EXPECT_NEAR(p[1], 2.0f, 1e-3);
  p = at(2.5, 2.5, 0.25);  // the block's centre is 0.5 from free space: beyond reach, unchanged
  EXPECT_FLOAT_EQ(p[0], 2.5f);
  EXPECT_FLOAT_EQ(p[1], 2.5f);
  EXPECT_FALSE(map.free(p[0], p[1]));
}

namespace {
/// A shipped map environment with its graph planner joined both ways: at edges (the default) and only at
/// nodes (the planner before issue 10).
struct MapPlanners {
  explicit MapPlanners(const std::string& name) : cfg(loadEnvConfig(name)), env(makeEnv(cfg)), map(*env->gridMap()) {
    edges = std::make_unique<GraphPlanner>(GraphPlanner::fromYaml(cfg["planner"], map, env->goalRadius()));
    YAML::Node legacy = YAML::Clone(cfg["planner"]);
    legacy["join"] = "nodes";
    nodes = std::make_unique<GraphPlanner>(GraphPlanner::fromYaml(legacy, map, env->goalRadius()));
  }
  Vector freePoint(Rng& rng) const {
    for (;;) {
      const Vector p = p2(static_cast<float>(rng.uniform(0, map.width())), static_cast<float>(rng.uniform(0, map.height())));
      if (map.free(p[0], p[1])) return p;
    }
  }
  YAML::Node cfg;
  std::unique_ptr<Env> env;
  const GridMap& map;
  std::unique_ptr<GraphPlanner> edges, nodes;
};
}  // namespace

/// The plan from `from` to `goal` is that goal alone; the node-joined planner's first goal has x = `old_x`.
void expectStraightToTheGoal(const MapPlanners& m, const Vector& from, const Vector& goal, float old_x) {
  const PlanResult p = m.edges->plan(from, goal);
  ASSERT_TRUE(p.ok) << p.message;
  ASSERT_EQ(p.goals.cols(), 1) << p.goals;
  EXPECT_LT((p.goals.col(0) - goal).norm(), 1e-5);
  const PlanResult old = m.nodes->plan(from, goal);
  ASSERT_TRUE(old.ok);
  EXPECT_NEAR(old.goals(0, 0), old_x, 1e-5) << "the planner joined at nodes only";
}

TEST(GraphPlanner, StartsBetweenTwoNodesGoOnToTheGoalAheadNotBackToTheNodeBehind) {
  MapPlanners d("dubins_hallway");
  // the car is in the hallway between node 3 (x 3.75) and node 4 (x 4.75), the goal 0.5 ahead: joined at
  // nodes only, the plan sent it back to (3.75, 1.75) first
  expectStraightToTheGoal(d, p2(4.0f, 1.75f), p2(4.5f, 1.75f), 3.75f);
  // between node 0 and junction A: straight to the goal, not past it to the junction (1.75) and back
  expectStraightToTheGoal(d, p2(1.0f, 1.75f), p2(1.5f, 1.75f), 1.75f);
  // a far goal: every goal of the plan lies ahead along the hallway, and the junction waypoints are kept
  const PlanResult p = d.edges->plan(p2(1.0f, 1.75f), p2(5.25f, 1.75f));
  ASSERT_TRUE(p.ok);
  Matrix expect(2, 4);
  expect << 1.75f, 2.75f, 3.75f, 4.75f, 1.75f, 1.75f, 1.75f, 1.75f;
  ASSERT_EQ(p.goals.cols(), 5) << p.goals;
  EXPECT_LT((p.goals.leftCols(4) - expect).norm(), 1e-5) << p.goals;

  // mid-way along the maze's second corridor (from (5.5, 3.5) to (1.5, 3.5)), the goal a little ahead:
  // HER's usual query (a later achieved goal of the same episode) gets that goal, not the corridor's end
  expectStraightToTheGoal(MapPlanners("snake_maze5"), p2(3.2f, 3.4f), p2(2.4f, 3.6f), 1.5f);
}

/// 1000 random free start/goal pairs on each map: no plan is longer than the node-joined planner's, and the
/// route still to go, planned afresh from each goal of the plan, decreases strictly from one goal to the next.
void checkRoutesGoForward(const std::string& name) {
  MapPlanners m(name);
  Rng rng(7);
  int shorter = 0;
  for (int n = 0; n < 1000; ++n) {
    const Vector a = m.freePoint(rng), b = m.freePoint(rng);
    const Matrix route = m.edges->route(a, b), old = m.nodes->route(a, b);
    ASSERT_GT(route.cols(), 0) << a.transpose() << " -> " << b.transpose();
    ASSERT_GT(old.cols(), 0);
    const double len = polylineLength(route), old_len = polylineLength(old);
    ASSERT_LE(len, old_len + 1e-3) << name << ": " << a.transpose() << " -> " << b.transpose();
    shorter += len < old_len - 1e-3;
    const PlanResult p = m.edges->plan(a, b);
    ASSERT_TRUE(p.ok) << p.message;
    expectValid(m.map, a, b, p, m.cfg["planner"]["goal_spacing"].as<double>(), m.env->goalRadius());
    double left = len;
    for (Eigen::Index k = 0; k < p.goals.cols(); ++k) {
      const Matrix rest = m.edges->route(p.goals.col(k), b);
      ASSERT_GT(rest.cols(), 0);
      const double now = polylineLength(rest);
      ASSERT_LT(now, left - 1e-4) << name << ": from " << a.transpose() << " to " << b.transpose() << ", goal " << k << " "
                                  << p.goals.col(k).transpose() << " leaves " << now << " to go, its predecessor " << left;
      left = now;
    }
  }
  std::printf("%s: %d of 1000 routes shorter than joining at nodes only, none longer\n", name.c_str(), shorter);
  EXPECT_GT(shorter, 100);
}

TEST(GraphPlanner, RoutesAreNeverLongerThanJoiningAtNodesAndAlwaysGoForwardOnDubins) { checkRoutesGoForward("dubins_hallway"); }
TEST(GraphPlanner, RoutesAreNeverLongerThanJoiningAtNodesAndAlwaysGoForwardOnSnakeMaze) { checkRoutesGoForward("snake_maze5"); }

TEST(GraphPlanner, RefusesAnUnknownJoinRule) {
  MapPlanners d("dubins_hallway");
  YAML::Node bad = YAML::Clone(d.cfg["planner"]);
  bad["join"] = "corners";
  try {
    GraphPlanner::fromYaml(bad, d.map, 0.1);
    FAIL() << "join: corners was accepted";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("'edges'"), std::string::npos) << e.what();
  }
}

TEST(GraphPlanner, ReplanningAtEachGoalOfAPlanKeepsTheNextGoalAheadOfTheCar) {
  // the acting-time tracker replans where the car reaches its goal (eq. 3); arriving along the plan, a new
  // first goal behind it (more than 120 degrees from the direction it came from) means turning round
  MapPlanners d("dubins_hallway");
  Rng rng(3);
  int switches = 0, behind_edges = 0, behind_nodes = 0;
  for (int i = 0; i < 1000; ++i) {
    const Vector a = d.freePoint(rng), b = d.freePoint(rng);
    for (const bool edges : {true, false}) {
      const GraphPlanner& planner = edges ? *d.edges : *d.nodes;
      const PlanResult p = planner.plan(a, b);
      ASSERT_TRUE(p.ok);
      Vector prev = a;
      for (Eigen::Index k = 0; k + 1 < p.goals.cols(); ++k) {
        const Vector at = p.goals.col(k), heading = at - prev;
        const PlanResult next = planner.plan(at, b);
        ASSERT_TRUE(next.ok);
        const bool behind = goalBehind(next.goals.col(0) - at, heading);
        (edges ? behind_edges : behind_nodes) += behind;
        switches += edges;
        prev = at;
      }
    }
  }
  std::printf("replans at a plan's goals with the next goal behind the car: %d of %d joined at edges, %d joined at nodes\n",
              behind_edges, switches, behind_nodes);
  EXPECT_EQ(behind_edges, 0);
  EXPECT_GT(behind_nodes, switches / 20);
}
