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

/// A CSV without its wall-clock columns, which no two runs share: from the first of steps_per_s or wall_time in its
/// header to the end of each row (train.csv, eval.csv); a CSV without them unchanged.
inline std::string withoutWallClock(const std::string& csv) {
  std::istringstream in(csv);
  std::string header;
  std::getline(in, header);
  std::size_t keep = 0, column = 0;  // the columns before the first wall-clock one
  for (std::size_t pos = 0;; ++column) {
    const std::size_t end = header.find(',', pos);
    const std::string name = header.substr(pos, end == std::string::npos ? std::string::npos : end - pos);
    if (name == "steps_per_s" || name == "wall_time") break;
    keep = column + 1;
    if (end == std::string::npos) return csv;
    pos = end + 1;
  }
  std::string out;
  std::istringstream all(csv);
  for (std::string line; std::getline(all, line);) {
    std::size_t cut = std::string::npos, pos = 0;
    for (std::size_t k = 0; k < keep; ++k, pos = cut + 1)  // the comma after the keep-th field
      if ((cut = line.find(',', pos)) == std::string::npos) break;
    out += line.substr(0, cut) + "\n";
  }
  return out;
}

/// A run folder's file as two runs of the same settings share it: a CSV without its wall-clock columns, other files
/// byte for byte.
inline std::string comparable(const std::filesystem::path& path) {
  const std::string bytes = readFile(path);
  return path.extension() == ".csv" ? withoutWallClock(bytes) : bytes;
}

}  // namespace gcp::core
