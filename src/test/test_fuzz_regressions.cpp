// Every input kept for the fuzz targets (issue 12, item 5) is replayed through the same entry points, built with
// the project's compiler: the seed corpus (src/fuzz/corpus/TARGET/) and the inputs that once crashed a target
// (src/fuzz/regressions/TARGET/). Each must be accepted or refused with a UsageError; anything else fails here.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "../fuzz/entries.h"
#include "gcp_core/util/types.h"

namespace fs = std::filesystem;

namespace {
int replay(const std::string& target, void (*entry)(const std::uint8_t*, std::size_t)) {
  int n = 0;
  for (const char* kind : {"corpus", "regressions"}) {
    const fs::path dir = fs::path(GCP_FUZZ_DIR) / kind / target;
    if (!fs::is_directory(dir)) continue;
    for (const auto& f : fs::directory_iterator(dir)) {
      std::ifstream in(f.path(), std::ios::binary);
      std::ostringstream s;
      s << in.rdbuf();
      const std::string bytes = s.str();
      try {
        entry(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
      } catch (const std::exception& e) {
        ADD_FAILURE() << f.path() << ": " << e.what();
      }
      ++n;
    }
  }
  return n;
}
}  // namespace

TEST(FuzzRegressions, EnvironmentYamls) { EXPECT_GE(replay("env_yaml", gcp::fuzz::envYaml), 6); }
TEST(FuzzRegressions, CaseFiles) { EXPECT_GE(replay("case_file", gcp::fuzz::caseFile), 3); }
TEST(FuzzRegressions, Checkpoints) { EXPECT_GE(replay("checkpoint", gcp::fuzz::checkpoint), 2); }
