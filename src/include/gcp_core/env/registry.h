#pragma once
#include <yaml-cpp/yaml.h>

#include <memory>
#include <string>
#include <vector>

#include "gcp_core/env/env.h"
#include "gcp_core/planner/planner.h"

namespace gcp::core {

/// Folder of the shipped environment YAML files (GCP_CONFIG_DIR overrides the built-in path).
std::string configDir();
/// Names of the environments found in configDir().
std::vector<std::string> environmentNames();
/// The environment YAML for a name; throws UsageError listing the known names.
YAML::Node loadEnvConfig(const std::string& name);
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
