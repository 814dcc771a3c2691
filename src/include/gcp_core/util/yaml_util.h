#pragma once
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "gcp_core/util/types.h"

namespace gcp::core {

/// Load a YAML file; throws UsageError naming the file and the parse error.
YAML::Node loadYamlFile(const std::string& path);
/// Required key of a map node; throws UsageError "missing key <where>.<key>".
YAML::Node need(const YAML::Node& node, const std::string& key, const std::string& where);
/// Scalar of a node converted to T; throws UsageError naming the key and the expected type.
template <typename T>
T as(const YAML::Node& node, const std::string& what) {
  try {
    return node.as<T>();
  } catch (const YAML::Exception&) {
    throw UsageError(what + " has the wrong type");
  }
}
/// Sequence of numbers as a vector, with an optional required size (-1: any).
Vector asVector(const YAML::Node& node, const std::string& what, int size = -1);
/// Parse a space-separated vector such as "1.5 3.5 0"; throws UsageError naming what.
Vector parseVector(const std::string& text, const std::string& what);

}  // namespace gcp::core
