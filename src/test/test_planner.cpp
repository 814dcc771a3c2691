// Graph planner: plans end at the final goal, never cross a wall, keep the goal spacing, answer for any
// free start and goal (HER asks about arbitrary achieved positions), and refuse bad requests with a reason.
#include <gtest/gtest.h>

#include <sstream>

#include "dubins_fixture.h"
#include "gcp_core/planner/graph_planner.h"

using namespace gcp::core;

namespace {
struct Fixture : test::DubinsFixture {
  double spacing = cfg["planner"]["goal_spacing"].as<double>();
};
Vector p2(float x, float y) { return (Vector(2) << x, y).finished(); }

void expectValid(const GridMap& map, const Vector& from, const Vector& goal, const PlanResult& p, double spacing) {
  ASSERT_TRUE(p.ok) << p.message;
  ASSERT_GE(p.goals.cols(), 1);
  EXPECT_LT((p.goals.col(p.goals.cols() - 1) - goal).norm(), 1e-5);
  Vector prev = from;
  for (Eigen::Index k = 0; k < p.goals.cols(); ++k) {
    EXPECT_TRUE(map.segmentFree(prev[0], prev[1], p.goals(0, k), p.goals(1, k)))
        << "segment " << k << " of the plan " << from.transpose() << " -> " << goal.transpose() << " crosses a wall: " << prev.transpose()
        << " -> " << p.goals.col(k).transpose();
    // the first goal may sit one goal radius further: a resampled point already reached (< 0.1) is dropped
    EXPECT_LE((p.goals.col(k) - prev).norm(), spacing + (k == 0 ? 0.1 : 0.0) + 1e-4);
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
