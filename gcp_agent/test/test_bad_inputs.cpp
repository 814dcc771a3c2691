// Every bad input of bad_inputs.yaml is refused (issue 12, item 4): exit code 2, an "error:" line that says what is
// wrong, and the shared run folder untouched (or, for damage a tool survives by design, a warning and exit 0). Prints the table of the closing note: inputs tried per
// interface, refused with the expected message, and anything else (accepted, other exit codes, signals).
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <random>
#include <sstream>
#include <vector>

#include "gcp_core/util/files.h"

#include "tool_run.h"

namespace fs = std::filesystem;

namespace {
using gcp::test::Result;
using gcp::test::run;

std::string replaceAll(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) s.replace(at, from.size(), to);
  return s;
}

/// Every file of a folder with its contents, to see that a refused input changed nothing.
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) files[fs::relative(e.path(), dir).string()] = gcp::core::readFile(e.path());
  return files;
}

std::string randomBytes(std::size_t n, unsigned seed) {
  std::mt19937 gen(seed);
  std::string s(n, '\0');
  for (char& c : s) c = static_cast<char>(gen() & 0xff);
  return s;
}

/// Damage one file of a run folder the way a crash, a disk or a user would.
void damage(const fs::path& file, const std::string& how, const fs::path& other) {
  std::string bytes = gcp::core::readFile(file);
  if (how == "truncate") {
    bytes.resize(bytes.size() / 2);
  } else if (how == "flip") {  // 200 bit flips spread over the file
    std::mt19937 gen(7);
    for (int i = 0; i < 200; ++i) bytes[gen() % bytes.size()] ^= static_cast<char>(1u << (gen() % 8));
  } else if (how == "flip_payload") {  // 200 bit flips in the second half only: the header stays valid
    std::mt19937 gen(9);
    for (int i = 0; i < 200; ++i) bytes[bytes.size() / 2 + gen() % (bytes.size() / 2)] ^= static_cast<char>(1u << (gen() % 8));
  } else if (how == "empty") {
    bytes.clear();
  } else if (how == "zeros") {
    std::fill(bytes.begin(), bytes.end(), '\0');
  } else if (how == "garbage_header") {
    const std::string g = randomBytes(64, 3);
    std::copy(g.begin(), g.end(), bytes.begin());
  } else if (how == "swap") {
    bytes = gcp::core::readFile(other / file.filename());
  } else if (how == "remove") {
    fs::remove(file);
    fs::remove(file.string() + ".prev");
    return;
  } else {
    FAIL() << "bad_inputs.yaml: unknown damage '" << how << "'";
  }
  std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
}

struct Tally {
  int tried = 0, refused = 0;
  std::vector<std::string> other;  ///< what happened to the inputs not refused as required
};

class BadInputs : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("gcp_bad_inputs_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    std::ofstream(dir_ / "small.yaml") << "sac:\n  hidden: [16]\n  batch_size: 16\n";
    for (const auto& [name, args] : std::vector<std::pair<std::string, std::string>>{
             {"run", "--agent gcp2"}, {"gcp_final", "--agent gcp_final"}, {"maze", "--env snake_maze5 --agent gcp2"}}) {
      const Result r = run(std::string(GCP_TRAIN) + " " + args + " --steps 400 --random-steps 200 --eval-every 400 --eval-episodes 1 --config " +
                           (dir_ / "small.yaml").string() + " --out " + (dir_ / name).string());
      ASSERT_EQ(r.code, 0) << r.out;
    }
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  static fs::path dir_;
};
fs::path BadInputs::dir_;
}  // namespace

TEST_F(BadInputs, EveryOneIsRefusedWithAMessageAndChangesNothing) {
  const YAML::Node table = YAML::LoadFile(GCP_BAD_INPUTS);
  const auto before = snapshot(dir_ / "run");
  std::vector<std::string> order;
  std::map<std::string, Tally> tally;
  int index = 0;
  for (const auto& c : table["cases"]) {
    const fs::path tmp = dir_ / ("case" + std::to_string(index++));
    fs::create_directories(tmp);
    auto fill = [&](std::string s) {
      for (const auto& [key, value] : std::vector<std::pair<std::string, std::string>>{
               {"{train}", GCP_TRAIN}, {"{eval}", GCP_EVAL}, {"{probe}", GCP_PROBE}, {"{run}", (dir_ / "run").string()}, {"{tmp}", tmp.string()}})
        s = replaceAll(s, key, value);
      return s;
    };
    if (c["files"])
      for (const auto& f : c["files"]) {
        const std::string text = f.second.as<std::string>();
        std::ofstream(tmp / f.first.as<std::string>(), std::ios::binary) << (text == "@binary" ? randomBytes(4096, 11) : text == "@empty" ? "" : text);
      }
    if (c["damage"]) {
      fs::copy(dir_ / "run", tmp / "run", fs::copy_options::recursive);
      const auto d = c["damage"];
      damage(tmp / "run" / d["file"].as<std::string>(), d["how"].as<std::string>(), d["from"] ? dir_ / d["from"].as<std::string>() : fs::path());
    }
    const std::string interface = c["interface"].as<std::string>();
    const std::string args = fill(c["args"].as<std::string>());
    const std::string expect = fill(c["expect"].as<std::string>());
    if (!tally.count(interface)) order.push_back(interface);
    Tally& t = tally[interface];
    ++t.tried;
    const Result r = run("timeout 60 " + args);
    const int exit_code = c["exit"] ? c["exit"].as<int>() : 2;
    const bool message = r.out.find(exit_code == 0 ? "warning: " : "error: ") != std::string::npos && r.out.find(expect) != std::string::npos;
    if (r.code == exit_code && message) {
      ++t.refused;
    } else {
      const std::string what = r.code == 0 ? "accepted" : r.code == 124 ? "hung (60 s)" : r.code < 0 ? "killed by a signal" : "exit " + std::to_string(r.code);
      t.other.push_back(what + ": " + c["args"].as<std::string>() + " -> " + r.out.substr(0, 300));
      ADD_FAILURE() << args << "\n  expected exit " << exit_code << " with a message containing '" << expect << "', got exit " << r.code << ":\n" << r.out;
    }
    EXPECT_TRUE(snapshot(dir_ / "run") == before) << args << " changed " << (dir_ / "run");
  }
  std::cout << "\n| interface | bad inputs tried | refused (exit 2) or survived (a damaged resume.bin) with the expected message | anything else |\n|---|---|---|---|\n";
  int tried = 0, refused = 0;
  for (const auto& i : order) {
    const Tally& t = tally[i];
    std::cout << "| " << i << " | " << t.tried << " | " << t.refused << " | " << t.other.size() << " |\n";
    tried += t.tried;
    refused += t.refused;
  }
  std::cout << "| all | " << tried << " | " << refused << " | " << tried - refused << " |\n";
  for (const auto& i : order)
    for (const auto& o : tally[i].other) std::cout << "  " << i << ": " << o << "\n";
  EXPECT_GE(tried, 150);  // the table is the evidence: it may grow, not shrink
}
