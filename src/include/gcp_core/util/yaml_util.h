#pragma once
#include <yaml-cpp/yaml.h>

#include <string>
#include <type_traits>
#include <vector>

#include "gcp_core/util/types.h"

namespace gcp::core {

/// Load a YAML file; throws UsageError naming the file and the parse error.
YAML::Node loadYamlFile(const std::string& path);
/// Required key of a map node; throws UsageError "missing key <where>.<key>".
YAML::Node need(const YAML::Node& node, const std::string& key, const std::string& where);
/// Scalar of a node converted to T; throws UsageError naming the key and the expected type.
/// What a value of type T looks like, for messages.
template <typename T>
const char* expected() {
  if constexpr (std::is_same_v<T, bool>) return "true or false";
  else if constexpr (std::is_integral_v<T> && std::is_unsigned_v<T>) return "an integer >= 0";
  else if constexpr (std::is_integral_v<T>) return "an integer";
  else if constexpr (std::is_floating_point_v<T>) return "a number";
  else if constexpr (std::is_same_v<T, std::string>) return "a string";
  else return "a list";
}
template <typename T>
T as(const YAML::Node& node, const std::string& what) {
  try {
    return node.as<T>();
  } catch (const YAML::Exception&) {
    const std::string got = node.IsScalar() ? ", got '" + node.Scalar() + "'" : "";
    throw UsageError(what + " has the wrong type: expected " + expected<T>() + got);
  }
}
/// The key of a map entry as text; throws UsageError naming `where` when it is not a plain scalar (a YAML complex
/// key such as `? [a, b]`, or a map used as a key).
std::string keyOf(const YAML::Node& key, const std::string& where);
/// lo <= v <= hi (lo < v when open_lo); false for NaN, so that every range check also refuses it.
inline bool inRange(double v, double lo, double hi, bool open_lo = false) { return (open_lo ? v > lo : v >= lo) && v <= hi; }
/// A finite number from lo to hi (lo excluded when open_lo); NaN, infinities and values out of range are refused
/// with the key, the range and the value given.
double numberIn(const YAML::Node& node, const std::string& what, double lo, double hi, bool open_lo = false);
/// An integer from lo to hi, refused like numberIn.
long integerIn(const YAML::Node& node, const std::string& what, long lo, long hi);
/// Sequence of finite numbers as a vector, with an optional required size (-1: any).
Vector asVector(const YAML::Node& node, const std::string& what, int size = -1);
/// Parse a space-separated vector such as "1.5 3.5 0"; throws UsageError naming what.
Vector parseVector(const std::string& text, const std::string& what);

}  // namespace gcp::core
