#pragma once
#include <yaml-cpp/yaml.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "gcp_core/env/env.h"
#include "gcp_core/planner/planner.h"

namespace gcp::core {

/// Folder of the shipped environment YAML files: GCP_CONFIG_DIR if set; else PREFIX/share/gcp_core/config when
/// libgcp_core is installed in PREFIX/lib (catkin's install space); else the source tree's config/.
std::string configDir();
/// Names of the environments found in configDir().
std::vector<std::string> environmentNames();
/// The environment YAML for a name; throws UsageError listing the known names.
YAML::Node loadEnvConfig(const std::string& name);
/// An environment class an environment YAML can name as its `type` (default: its name).
struct EnvType {
  std::string name, doc;
  std::function<std::unique_ptr<Env>(const YAML::Node& env_config)> make;
};
/// A planner an environment YAML can name as planner.type (and --planner / ~planner_type select).
struct PlannerType {
  std::string name, doc;
  std::function<std::unique_ptr<Planner>(const YAML::Node& env_config, const Env& env)> make;
};
/// The tables every factory, help text and launch-file doc is made from (a new entry is one line here and its files).
const std::vector<EnvType>& envTypes();
const std::vector<PlannerType>& plannerTypes();
/// The planner names joined by `sep`, e.g. "graph | line | ompl".
std::string plannerNames(const std::string& sep = " | ");

/// Build the environment described by an environment YAML.
std::unique_ptr<Env> makeEnv(const YAML::Node& env_config);
/// Build the planner named by the YAML's planner.type for that environment: graph (the expert waypoint
/// graph), line (evenly spaced goals towards the final goal) or ompl (an OMPL geometric planner on the map,
/// settings in the YAML's ompl section, goal spacing from planner.goal_spacing).
std::unique_ptr<Planner> makePlanner(const YAML::Node& env_config, const Env& env);
/// Make `type` the environment YAML's planner (what --planner and ~planner_type select); "" keeps it.
/// Throws UsageError for an unknown type.
void selectPlanner(YAML::Node& env_config, const std::string& type);

}  // namespace gcp::core
