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

/// A CSV without its last column: train.csv less steps_per_s, the wall clock's, which no two runs share.
inline std::string withoutLastColumn(const std::string& csv) {
  std::istringstream in(csv);
  std::string out;
  for (std::string line; std::getline(in, line);) out += line.substr(0, line.rfind(',')) + "\n";
  return out;
}

}  // namespace gcp::core
