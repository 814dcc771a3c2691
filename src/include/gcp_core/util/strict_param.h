#pragma once
// Node parameters read strictly. ros::NodeHandle::param gives the default when a parameter is set with the wrong
// type (`_seed:=abc` is a string), so a typo trains with a value nobody asked for; strictParam refuses it instead.
// A template over the handle, so that the core needs no ROS header: any type with hasParam and getParam works.
#include <string>

#include "gcp_core/util/types.h"
#include "gcp_core/util/yaml_util.h"

namespace gcp::core {

template <typename T, typename Handle>
T strictParam(const Handle& nh, const std::string& name, const T& fallback) {
  if (!nh.hasParam(name)) return fallback;
  T value{};
  if (nh.getParam(name, value)) return value;
  throw UsageError("~" + name + " has the wrong type: expected " + expected<T>() + " (e.g. _" + name + ":=... on the command line, or " +
                   "<param name=\"" + name + "\" type=\"...\"> in a launch file)");
}

}  // namespace gcp::core
