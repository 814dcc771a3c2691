#pragma once
// Reading a whole file, for the tools and the tests that compare run folders byte for byte.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace gcp::core {

/// The bytes of a file, exactly; "" when it cannot be read.
inline std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace gcp::core
