#pragma once
// Shared test fixture: the shipped Dubins Hallway and its planner, with points given in map cells so
// that the tests read like the ASCII map (cell (3.5, 3.5) is the centre of junction A) at any cell size.
#include <memory>

#include "gcp_core/env/dubins_hallway.h"
#include "gcp_core/env/registry.h"
#include "gcp_core/planner/planner.h"

namespace gcp::core::test {

struct DubinsFixture {
  YAML::Node cfg = loadEnvConfig("dubins_hallway");
  DubinsHallway env{cfg};
  std::unique_ptr<Planner> planner = makePlanner(cfg, env);
  float cell = static_cast<float>(env.map().cellSize());

  /// A point at (cx, cy) in cell units.
  Vector at(float cx, float cy) const { return (Vector(2) << cx * cell, cy * cell).finished(); }
  /// A start pose (x, y in cells, heading in rad).
  Vector pose(float cx, float cy, float th) const { return (Vector(3) << cx * cell, cy * cell, th).finished(); }
};

}  // namespace gcp::core::test
