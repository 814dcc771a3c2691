// Golden runs: short training runs of every environment and agent family whose output files (eval.csv,
// transitions.csv, checkpoint.bin, train.csv without its wall-clock column) must hash to the figures recorded in
// test/golden/runs.txt. They pin behaviour across refactors: a change that alters any of them alters what every
// run does. Re-record only for a deliberate change of behaviour, and say so in the commit:
//   GCP_GOLDEN_RECORD=src/test/golden/runs.txt build/devel/lib/gcp_core/gcp_core_tests --gtest_filter='Golden.*'
// Float results depend on the instruction set the core was compiled for (-march=native picks Eigen's kernels), so
// the hashes hold on the instruction set they were recorded on; elsewhere the test says so and skips.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>

#include "gcp_core/train/trainer.h"
#include "gcp_core/util/files.h"

using namespace gcp::core;
namespace fs = std::filesystem;

namespace {
std::string fnv1a(const std::string& bytes) {
  std::uint64_t h = 1469598103934665603ull;
  for (const unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
  std::ostringstream o;
  o << std::hex << std::setw(16) << std::setfill('0') << h;
  return o.str();
}

/// The vector instruction sets the kernels were compiled for: what the hashes depend on.
std::string isa() {
  std::string s;
#ifdef __AVX512F__
  s += "avx512f ";
#endif
#ifdef __AVX2__
  s += "avx2 ";
#endif
#ifdef __FMA__
  s += "fma ";
#endif
  return s.empty() ? "sse2" : s.substr(0, s.size() - 1);
}

struct Case {
  const char* env;
  const char* agent;
};
// every agent family on Dubins, and the method and one baseline on each other environment
const Case kCases[] = {{"dubins_hallway", "gcp2"},  {"dubins_hallway", "gcp3"},       {"dubins_hallway", "gcp_final"},
                       {"dubins_hallway", "sac_her"}, {"dubins_hallway", "sac_her_seq"}, {"snake_maze5", "gcp2"},
                       {"snake_maze5", "sac_her"},    {"gc_cartpole", "gcp2"},          {"gc_cartpole", "sac_her_seq"},
                       {"gc_humanoid_walk", "gcp2"}};

/// file name -> hash for one short run of `c`.
std::map<std::string, std::string> runHashes(const Case& c, int threads = 1, std::vector<int> hidden = {32, 32},
                                             RunOptions::Overlap overlap = RunOptions::Overlap::Auto) {
  YAML::Node over;
  over["threads"] = threads;
  over["seed"] = 7;
  over["steps"] = 400;
  over["random_steps"] = 200;
  over["eval_every"] = 200;
  over["eval_episodes"] = 2;
  over["sac"]["hidden"] = hidden;
  over["sac"]["batch_size"] = 32;
  const fs::path dir = fs::temp_directory_path() / ("gcp_golden_" + std::string(c.env) + "_" + c.agent + "_" + std::to_string(threads) + "_" +
                                                 std::to_string(static_cast<int>(overlap)) + "_" +
                                                 std::to_string(::getpid()));
  fs::remove_all(dir);
  std::ostringstream log;
  RunOptions options;
  options.transitions = true;
  options.overlap = overlap;
  Trainer(TrainConfig::resolve(c.env, c.agent, over)).run(dir.string(), log, options);
  std::map<std::string, std::string> h;
  for (const char* f : {"eval.csv", "transitions.csv", "checkpoint.bin", "best.bin", "config.yaml"}) h[f] = fnv1a(gcp::core::comparable(dir / f));
  h["train.csv"] = fnv1a(gcp::core::comparable(dir / "train.csv"));
  fs::remove_all(dir);
  return h;
}

fs::path goldenFile() { return fs::path(GCP_TEST_SOURCE_DIR) / "golden" / "runs.txt"; }
}  // namespace

TEST(Golden, ShortRunsOfEveryAgentFamilyMatchTheirRecordedHashes) {
  if (const char* out = std::getenv("GCP_GOLDEN_RECORD")) {
    std::ofstream o(out);
    o << "# Golden runs (src/test/test_golden.cpp): env agent file fnv1a-64. isa " << isa() << "\n";
    for (const Case& c : kCases)
      for (const auto& [file, hash] : runHashes(c)) o << c.env << " " << c.agent << " " << file << " " << hash << "\n";
    GTEST_SKIP() << "recorded " << out;
  }
  std::ifstream in(goldenFile());
  ASSERT_TRUE(in) << "no " << goldenFile() << ": record it (see the top of test_golden.cpp)";
  std::string header;
  std::getline(in, header);
  const std::string recorded_isa = header.substr(header.find("isa ") + 4);
  if (recorded_isa != isa()) GTEST_SKIP() << "hashes recorded for " << recorded_isa << ", this build uses " << isa();
  std::map<std::string, std::string> want;
  for (std::string env, agent, file, hash; in >> env >> agent >> file >> hash;) want[env + " " + agent + " " + file] = hash;
  ASSERT_EQ(want.size(), std::size(kCases) * 6u);
  for (const Case& c : kCases)
    for (const auto& [file, hash] : runHashes(c)) {
      const std::string key = std::string(c.env) + " " + c.agent + " " + file;
      EXPECT_EQ(hash, want[key]) << key << " differs from the recorded run";
    }
}

// Two threads split an update into two lanes (the twin critics, a layer's two gradient products, halves of the
// optimiser step); each lane computes what the serial update does, so the run is the same bytes.
TEST(Golden, TwoThreadsGiveTheBytesOfOne) {
  for (const Case& c : {Case{"dubins_hallway", "gcp2"}, Case{"gc_humanoid_walk", "gcp2"}}) {
    const auto one = runHashes(c, 1, {64, 64}), two = runHashes(c, 2, {64, 64});
    for (const auto& [file, hash] : one)
      if (file != "config.yaml") {
        EXPECT_EQ(two.at(file), hash) << c.env << " " << file << " differs between 1 and 2 threads";
      }
  }
}

// With overlap, each update's next batch is drawn before the update and completed on a second thread during it;
// an episode stored in between rewinds the stream and draws it again. Episodes end every few steps here (Dubins
// within 50) and the maze's 5-step targets call the planner inside the batch, so both paths are taken often.
TEST(Golden, OverlappedBatchesGiveTheBytesOfSerialOnes) {
  using O = RunOptions::Overlap;
  for (const Case& c : {Case{"dubins_hallway", "gcp2"}, Case{"snake_maze5", "gcp2"}, Case{"gc_cartpole", "sac_her_seq"}})
    for (const int threads : {1, 2}) {
      const auto off = runHashes(c, threads, {32, 32}, O::Off), on = runHashes(c, threads, {32, 32}, O::On);
      for (const auto& [file, hash] : off)
        if (file != "config.yaml") {
          EXPECT_EQ(on.at(file), hash) << c.env << " " << c.agent << " " << file << " on " << threads << " threads differs with overlap";
        }
    }
}
