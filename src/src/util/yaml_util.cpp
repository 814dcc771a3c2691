#include "gcp_core/util/yaml_util.h"

#include <cmath>
#include <sstream>

namespace gcp::core {

YAML::Node loadYamlFile(const std::string& path) {
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw UsageError("cannot read YAML file " + path);
  } catch (const YAML::Exception& e) {
    throw UsageError("malformed YAML in " + path + ": " + e.what());
  }
}

YAML::Node need(const YAML::Node& node, const std::string& key, const std::string& where) {
  if (!node.IsMap() || !node[key]) throw UsageError("missing key " + where + "." + key);
  return node[key];
}

Vector asVector(const YAML::Node& node, const std::string& what, int size) {
  if (!node.IsSequence()) throw UsageError(what + " must be a list of numbers");
  if (size >= 0 && static_cast<int>(node.size()) != size)
    throw UsageError(what + " has " + std::to_string(node.size()) + " values, expected " + std::to_string(size));
  Vector v(node.size());
  for (std::size_t i = 0; i < node.size(); ++i) v[static_cast<Eigen::Index>(i)] = as<float>(node[i], what);
  return v;
}

Vector parseVector(const std::string& text, const std::string& what) {
  std::istringstream in(text);
  std::vector<float> vals;
  std::string tok;
  while (in >> tok) {
    std::size_t used = 0;
    float v = 0;
    try {
      v = std::stof(tok, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != tok.size() || !std::isfinite(v)) throw UsageError(what + ": '" + tok + "' is not a finite number");
    vals.push_back(v);
  }
  return Eigen::Map<Vector>(vals.data(), static_cast<Eigen::Index>(vals.size()));
}

}  // namespace gcp::core
