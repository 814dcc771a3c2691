// The tools as a user runs them: bad names, files and sizes give a one-line error and exit code 2;
// a valid case file is evaluated and success_rate is the last line.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace {
struct Result {
  int code;
  std::string out;
};

Result run(const std::string& cmd) {
  Result r{0, ""};
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  char buf[512];
  while (std::fgets(buf, sizeof buf, p) != nullptr) r.out += buf;
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::string lastLine(const std::string& s) {
  std::string t = s;
  while (!t.empty() && t.back() == '\n') t.pop_back();
  return t.substr(t.rfind('\n') + 1);
}

int lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

class Tools : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("gcp_cli_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    const Result r = run(std::string(GCP_TRAIN) + " --agent gcp2 --steps 600 --random-steps 300 --eval-every 300 --out " + (dir_ / "run").string() +
                         " --config " + writeFile("small.yaml", "sac:\n  hidden: [16]\n  batch_size: 16\n"));
    ASSERT_EQ(r.code, 0) << r.out;
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  static std::string writeFile(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return (dir_ / name).string();
  }
  static std::string eval(const std::string& cases) { return std::string(GCP_EVAL) + " --run " + (dir_ / "run").string() + " --cases " + cases; }
  static fs::path dir_;
};
fs::path Tools::dir_;
}  // namespace

TEST_F(Tools, TrainRefusesUnknownNamesWithExitCode2) {
  for (const auto& [args, msg] : std::vector<std::pair<std::string, std::string>>{
           {"--env maze --out /tmp/x", "unknown environment 'maze'"},
           {"--agent dqn --out /tmp/x", "unknown agent 'dqn'"},
           {"--out /tmp/x --seed abc", "--seed expects an integer"},
           {"--bogus 1", "unknown flag --bogus"},
           {"--agent gcp2", "--out DIR is required"}}) {
    const Result r = run(std::string(GCP_TRAIN) + " " + args);
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_EQ(lines(r.out), 1) << r.out;
    EXPECT_NE(r.out.find("gcp_train: error: " + msg), std::string::npos) << r.out;
  }
}

TEST_F(Tools, TrainWritesTheRunFolder) {
  for (const char* f : {"config.yaml", "train.csv", "eval.csv", "checkpoint.bin"}) EXPECT_TRUE(fs::exists(dir_ / "run" / f)) << f;
  std::ifstream in(dir_ / "run" / "eval.csv");
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header.rfind("step,success_rate,mean_time_to_goal,mean_return", 0), 0u);
}

TEST_F(Tools, EvalRunsACaseFileAndPrintsSuccessRateLast) {
  const Result r = run(eval(writeFile("cases.csv", "start,goal\n0.75 1.75 0,5.25 1.75\n\"0.75 1.75 0\",1.75 2.6\n")));
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(lastLine(r.out).rfind("success_rate: ", 0), 0u) << r.out;
  std::ifstream res(dir_ / "run" / "eval_cases" / "results.csv");
  std::stringstream s;
  s << res.rdbuf();
  EXPECT_EQ(lines(s.str()), 3) << s.str();  // header + 2 cases
  EXPECT_TRUE(fs::exists(dir_ / "run" / "eval_cases" / "trajectories.csv"));
}

TEST_F(Tools, EvalRefusesBadCaseFilesWithExitCode2) {
  for (const auto& [text, msg] : std::vector<std::pair<std::string, std::string>>{
           {"from,to\n1 2 3,4 5\n", "header must name the columns start and goal"},
           {"start,goal\n0.75 1.75,5.25 1.75\n", "start has 2 values, dubins_hallway expects 3 (x y theta)"},
           {"start,goal\n0.75 1.75 0,5.25\n", "goal has 1 values, dubins_hallway expects 2"},
           {"start,goal\n0.75 1.75 zero,5.25 1.75\n", "'zero' is not a finite number"},
           {"start,goal\n0.75 1.75 0,1.25 2.75\n", "goal (1.250000, 2.750000) is in a wall"},
           {"start,goal\n", "has no cases"}}) {
    const Result r = run(eval(writeFile("bad.csv", text)));
    EXPECT_EQ(r.code, 2) << text << r.out;
    EXPECT_EQ(lines(r.out), 1) << r.out;
    EXPECT_NE(r.out.find("gcp_eval: error: "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find(msg), std::string::npos) << text << " -> " << r.out;
  }
  const Result missing = run(std::string(GCP_EVAL) + " --run /nonexistent");
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.out.find("has no config.yaml"), std::string::npos);
}
