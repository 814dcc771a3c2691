#include "gcp_core/util/yaml_util.h"

#include <cmath>
#include <filesystem>
#include <sstream>

namespace gcp::core {

YAML::Node loadYamlFile(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw UsageError(path + " is a folder; expected a YAML file");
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
  for (std::size_t i = 0; i < node.size(); ++i) {
    v[static_cast<Eigen::Index>(i)] = as<float>(node[i], what);
    if (!std::isfinite(v[static_cast<Eigen::Index>(i)]))
      throw UsageError(what + " value " + std::to_string(i + 1) + " is '" + node[i].Scalar() + "': every value must be a finite number");
  }
  return v;
}

std::string keyOf(const YAML::Node& key, const std::string& where) {
  if (!key.IsScalar()) throw UsageError(where + " has a key that is not a name (a list or map used as a key)");
  return key.Scalar();
}

double numberIn(const YAML::Node& node, const std::string& what, double lo, double hi, bool open_lo) {
  const double v = as<double>(node, what);
  if (inRange(v, lo, hi, open_lo)) return v;
  std::ostringstream s;
  s << what << " must be a number in " << (open_lo ? "(" : "[") << lo << ", " << hi << "], got " << node.Scalar();
  throw UsageError(s.str());
}

long integerIn(const YAML::Node& node, const std::string& what, long lo, long hi) {
  const long v = as<long>(node, what);
  if (v >= lo && v <= hi) return v;
  throw UsageError(what + " must be an integer from " + std::to_string(lo) + " to " + std::to_string(hi) + ", got " + node.Scalar());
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
