#include "gcp_core/env/registry.h"

#include <dlfcn.h>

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
  // An installed libgcp_core (PREFIX/lib) reads PREFIX/share/gcp_core/config, wherever PREFIX was moved to; the
  // devel space has no such folder and reads the source tree's.
  Dl_info info;
  if (dladdr(reinterpret_cast<void*>(&configDir), &info) != 0 && info.dli_fname != nullptr) {
    std::error_code ec;
    const fs::path lib = fs::weakly_canonical(fs::absolute(info.dli_fname, ec), ec);
    const fs::path installed = lib.parent_path().parent_path() / "share" / "gcp_core" / "config";
    if (!ec && fs::is_directory(installed / "envs", ec)) return installed.string();
  }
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

namespace {
/// The planners that plan on a 2-D occupancy map need one.
const GridMap& mapOf(const Env& env, const std::string& planner) {
  if (env.gridMap() == nullptr) throw UsageError("planner type '" + planner + "' needs a 2-D map environment");
  return *env.gridMap();
}

template <class T>
std::string joined(const std::vector<T>& table, const std::string& sep, const std::string& last_sep) {
  std::string s;
  for (std::size_t i = 0; i < table.size(); ++i) s += (i == 0 ? "" : i + 1 == table.size() ? last_sep : sep) + table[i].name;
  return s;
}
}  // namespace

const std::vector<EnvType>& envTypes() {
  static const std::vector<EnvType> table{
      {"dubins_hallway", "kinematic car at constant speed in a hallway map", [](const YAML::Node& c) { return std::make_unique<DubinsHallway>(c); }},
      {"point_maze", "MuJoCo point mass in a grid maze (snake_maze5)", [](const YAML::Node& c) { return std::make_unique<SnakeMaze>(c); }},
      {"gc_cartpole", "cart-pole whose goals are cart positions", [](const YAML::Node& c) { return std::make_unique<GcCartpole>(c); }},
      {"gc_humanoid", "MuJoCo humanoid walking to (x, y) goals", [](const YAML::Node& c) { return std::make_unique<GcHumanoid>(c); }},
  };
  return table;
}

const std::vector<PlannerType>& plannerTypes() {
  static const std::vector<PlannerType> table{
      {"graph", "shortest route on the expert waypoint graph, joined at edges",
       [](const YAML::Node& c, const Env& env) {
         return std::make_unique<GraphPlanner>(GraphPlanner::fromYaml(c["planner"], mapOf(env, "graph"), env.goalRadius()));
       }},
      {"line", "evenly spaced goals on the straight line to the final goal",
       [](const YAML::Node& c, const Env& env) { return std::make_unique<LinePlanner>(LinePlanner::fromYaml(c["planner"], env.goalDim(), env.goalRadius())); }},
      {"ompl", "an OMPL geometric planner on the map (settings: the YAML's ompl section)",
       [](const YAML::Node& c, const Env& env) {
         return std::make_unique<OmplPlanner>(OmplPlanner::fromYaml(c["ompl"], mapOf(env, "ompl"),
                                                                    as<double>(need(c["planner"], "goal_spacing", "env.planner"), "env.planner.goal_spacing"),
                                                                    env.goalRadius()));
       }},
  };
  return table;
}

std::string plannerNames(const std::string& sep) { return joined(plannerTypes(), sep, sep); }

std::unique_ptr<Env> makeEnv(const YAML::Node& c) {
  const auto name = as<std::string>(need(c, "name", "env"), "env.name");
  const auto type = c["type"] ? as<std::string>(c["type"], "env.type") : name;
  for (const auto& e : envTypes())
    if (e.name == type) return e.make(c);
  throw UsageError("environment '" + name + "' has an unknown type '" + type + "'; expected " + joined(envTypes(), ", ", " or "));
}

std::unique_ptr<Planner> makePlanner(const YAML::Node& c, const Env& env) {
  const auto p = need(c, "planner", "env");
  const auto type = as<std::string>(need(p, "type", "env.planner"), "env.planner.type");
  for (const auto& t : plannerTypes())
    if (t.name == type) return t.make(c, env);
  throw UsageError("unknown planner type '" + type + "'; expected " + joined(plannerTypes(), ", ", " or "));
}

void selectPlanner(YAML::Node& c, const std::string& type) {
  if (type.empty()) return;
  const auto& table = plannerTypes();
  if (std::none_of(table.begin(), table.end(), [&](const PlannerType& t) { return t.name == type; }))
    throw UsageError("unknown planner '" + type + "'; expected " + joined(table, ", ", " or "));
  if (!c["planner"]) throw UsageError("environment YAML has no planner section");
  c["planner"]["type"] = type;
}

}  // namespace gcp::core
