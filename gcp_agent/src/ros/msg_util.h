// Conversions between message arrays and core vectors.
#pragma once
#include <vector>

#include "gcp_core/util/types.h"

namespace gcp::agent {

inline core::Vector vec(const std::vector<float>& v) { return Eigen::Map<const core::Vector>(v.data(), static_cast<Eigen::Index>(v.size())); }
inline std::vector<float> floats(const Eigen::Ref<const core::Matrix>& m) { return {m.data(), m.data() + m.size()}; }

}  // namespace gcp::agent
