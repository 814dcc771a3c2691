#include "gcp_core/env/registry.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "gcp_core/env/dubins_hallway.h"
#include "gcp_core/env/gc_cartpole.h"
#include "gcp_core/env/gc_humanoid.h"
#include "gcp_core/env/snake_maze.h"
#include "gcp_core/planner/graph_planner.h"
#include "gcp_core/planner/line_planner.h"
#include "gcp_core/planner/ompl_planner.h"
#include "gcp_core/util/yaml_util.h"

namespace gcp::core {
namespace fs = std::filesystem;

std::string configDir() {
  if (const char* d = std::getenv("GCP_CONFIG_DIR")) return d;
  return GCP_CORE_CONFIG_DIR;
}

std::vector<std::string> environmentNames() {
  std::vector<std::string> names;
  const fs::path dir = fs::path(configDir()) / "envs";
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.path().extension() == ".yaml") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

YAML::Node loadEnvConfig(const std::string& name) {
  const auto names = environmentNames();
  if (std::find(names.begin(), names.end(), name) == names.end()) {
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
    throw UsageError("unknown environment '" + name + "'; available: " + (list.empty() ? "(none found in " + configDir() + "/envs)" : list));
  }
  return loadYamlFile((fs::path(configDir()) / "envs" / (name + ".yaml")).string());
}

std::unique_ptr<Env> makeEnv(const YAML::Node& c) {
  const auto name = as<std::string>(need(c, "name", "env"), "env.name");
  const auto type = c["type"] ? as<std::string>(c["type"], "env.type") : name;
  if (type == "dubins_hallway") return std::make_unique<DubinsHallway>(c);
  if (type == "point_maze") return std::make_unique<SnakeMaze>(c);
  if (type == "gc_cartpole") return std::make_unique<GcCartpole>(c);
  if (type == "gc_humanoid") return std::make_unique<GcHumanoid>(c);
  throw UsageError("environment '" + name + "' has an unknown type '" + type +
                   "'; expected dubins_hallway, point_maze, gc_cartpole or gc_humanoid");
}

std::unique_ptr<Planner> makePlanner(const YAML::Node& c, const Env& env) {
  const auto p = need(c, "planner", "env");
  const auto type = as<std::string>(need(p, "type", "env.planner"), "env.planner.type");
  if (type == "graph") {
    if (env.gridMap() == nullptr) throw UsageError("planner type 'graph' needs a 2-D map environment");
    return std::make_unique<GraphPlanner>(GraphPlanner::fromYaml(p, *env.gridMap(), env.goalRadius()));
  }
  if (type == "line") return std::make_unique<LinePlanner>(LinePlanner::fromYaml(p, env.goalDim(), env.goalRadius()));
  if (type == "ompl") {
    if (env.gridMap() == nullptr) throw UsageError("planner type 'ompl' needs a 2-D map environment");
    return std::make_unique<OmplPlanner>(OmplPlanner::fromYaml(
        c["ompl"], *env.gridMap(), as<double>(need(p, "goal_spacing", "env.planner"), "env.planner.goal_spacing"), env.goalRadius()));
  }
  throw UsageError("unknown planner type '" + type + "'; expected graph, line or ompl");
}

void selectPlanner(YAML::Node& c, const std::string& type) {
  if (type.empty()) return;
  if (type != "graph" && type != "line" && type != "ompl") throw UsageError("unknown planner '" + type + "'; expected graph, line or ompl");
  if (!c["planner"]) throw UsageError("environment YAML has no planner section");
  c["planner"]["type"] = type;
}

}  // namespace gcp::core
