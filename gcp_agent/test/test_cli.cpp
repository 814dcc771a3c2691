// The tools as a user runs them: bad names, files and sizes give a one-line error and exit code 2;
// a valid case file is evaluated and success_rate is the last line.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <vector>
#include <sstream>

#include "gcp_core/util/files.h"
#include "tool_run.h"

namespace fs = std::filesystem;

namespace {
using gcp::test::Result;
using gcp::test::run;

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
  static std::string eval(const fs::path& cases) { return eval(cases.string()); }
  static std::string eval(const std::string& cases) { return std::string(GCP_EVAL) + " --run " + (dir_ / "run").string() + " --cases " + cases; }
  static fs::path dir_;
};
fs::path Tools::dir_;
}  // namespace

TEST_F(Tools, TrainRefusesUnknownNamesWithExitCode2) {
  for (const auto& [args, msg] : std::vector<std::pair<std::string, std::string>>{
           {"--env maze --out /tmp/x", "unknown environment 'maze'"},
           {"--agent dqn --out /tmp/x", "unknown agent 'dqn'"},
           {"--out /tmp/x --seed abc", "--seed abc: config.seed has the wrong type: expected an integer >= 0, got 'abc'"},
           {"--out /tmp/x --sac-gamma 1.5", "--sac-gamma 1.5: sac.gamma must be in (0, 1)"},
           {"--bogus 1", "unknown flag --bogus"},
           {"--agent gcp2", "--out DIR is required"}}) {
    const Result r = run(std::string(GCP_TRAIN) + " " + args);
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_EQ(lines(r.out), 1) << r.out;
    EXPECT_NE(r.out.find("gcp_train: error: " + msg), std::string::npos) << r.out;
  }
}

TEST_F(Tools, TrainHelpShowsTheDefaultsOfTheEnvironmentGiven) {
  // "default: the environment's" made concrete: the values a run of that environment would get
  const Result maze = run(std::string(GCP_TRAIN) + " --env snake_maze5 --help");
  ASSERT_EQ(maze.code, 0) << maze.out;
  for (const char* line : {"defaults for --env snake_maze5 --agent gcp2", "  --eval-every              2500\n", "  --steps                   60000\n",
                           "  --n-step                  5\n", "  --sac-hidden              [512, 512]\n", "  --her-relabel-prob        0.8\n"})
    EXPECT_NE(maze.out.find(line), std::string::npos) << line << " not in:\n" << maze.out;
  const Result humanoid = run(std::string(GCP_TRAIN) + " --env gc_humanoid_walk --help");
  EXPECT_NE(humanoid.out.find("  --random-steps            50000\n"), std::string::npos) << humanoid.out;
  EXPECT_NE(humanoid.out.find("  --eval-every              50000\n"), std::string::npos) << humanoid.out;
  const Result dubins = run(std::string(GCP_TRAIN) + " --help");
  EXPECT_NE(dubins.out.find("  --eval-every              5000\n"), std::string::npos) << dubins.out;
  EXPECT_EQ(run(std::string(GCP_TRAIN) + " --env nope --help").code, 2);
}

TEST_F(Tools, TrainTakesBooleanFlagsAloneOrWithAValue) {
  const fs::path out = dir_ / "booleans";
  const Result r = run(std::string(GCP_TRAIN) + " --out " + out.string() +
                       " --steps 20 --random-steps 20 --eval-every 20 --eval-episodes 1 --goal-deltas=false --her-clip-all --transitions --force false");
  ASSERT_EQ(r.code, 0) << r.out;
  const std::string cfg = gcp::core::readFile(out / "config.yaml");
  EXPECT_NE(cfg.find("goal_deltas: false"), std::string::npos) << cfg;
  EXPECT_NE(cfg.find("clip_all: true"), std::string::npos) << cfg;
  EXPECT_TRUE(fs::exists(out / "transitions.csv")) << "--transitions alone is true";
  const Result again = run(std::string(GCP_TRAIN) + " --out " + out.string() + " --steps 20 --force=false");
  EXPECT_EQ(again.code, 2) << "--force=false is no --force: the folder is refused\n" << again.out;
  EXPECT_NE(run(std::string(GCP_TRAIN) + " --out " + out.string() + " --steps").out.find("--steps needs a value"), std::string::npos);
}

TEST_F(Tools, TrainSetsAnyConfigKeyWithSet) {
  const fs::path out = dir_ / "set";
  const Result r = run(std::string(GCP_TRAIN) + " --out " + out.string() + " --steps 20 --random-steps 20 --eval-every 20 --eval-episodes 1" +
                       " --set sac.gamma=0.97 --set her.mode=fg_only --set env_config.planner.goal_spacing=0.5 --set sac.hidden=[64,64]");
  ASSERT_EQ(r.code, 0) << r.out;
  const YAML::Node cfg = YAML::LoadFile((out / "config.yaml").string());
  EXPECT_FLOAT_EQ(cfg["sac"]["gamma"].as<float>(), 0.97f);
  EXPECT_EQ(cfg["her"]["mode"].as<std::string>(), "fg_only");
  EXPECT_DOUBLE_EQ(cfg["env_config"]["planner"]["goal_spacing"].as<double>(), 0.5);
  EXPECT_EQ(cfg["sac"]["hidden"][1].as<int>(), 64);
  for (const auto& [args, msg] : std::vector<std::pair<std::string, std::string>>{
           {"--set sac.gama=0.9", "--set sac.gama: not a config.yaml key"},
           {"--set sac.gamma=2", "sac.gamma must be in (0, 1)"},
           {"--set env_config.planner.jion=nodes", "unknown key env_config.planner.jion"},
           {"--set gamma", "--set gamma: expected KEY=VALUE"}}) {
    const Result bad = run(std::string(GCP_TRAIN) + " --out " + (dir_ / "set_bad").string() + " " + args);
    EXPECT_EQ(bad.code, 2) << args;
    EXPECT_NE(bad.out.find(msg), std::string::npos) << args << ": " << bad.out;
  }
}

// scripts/experiment and scripts/sweep keep a run only if its config.yaml is what the same command prints now
TEST_F(Tools, PrintConfigGivesTheConfigYamlTheRunWrote) {
  const std::string flags = " --agent gcp2 --steps 600 --random-steps 300 --eval-every 300 --config " + (dir_ / "small.yaml").string();
  const Result r = run(std::string(GCP_TRAIN) + flags + " --print-config");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(r.out, gcp::core::readFile(dir_ / "run" / "config.yaml"));
  // the same settings reached another way print the same bytes; another value does not
  EXPECT_EQ(run(std::string(GCP_TRAIN) + " --agent gcp2 --steps 600 --random-steps 300 --eval-every 300 --set sac.hidden=[16] "
                                         "--sac-batch-size 16 --print-config").out, r.out);
  EXPECT_NE(run(std::string(GCP_TRAIN) + flags + " --seed 1 --print-config").out, r.out);
  EXPECT_FALSE(fs::exists(dir_ / "printed"));
  EXPECT_EQ(run(std::string(GCP_TRAIN) + flags + " --print-config --out " + (dir_ / "printed").string()).code, 0);
  EXPECT_FALSE(fs::exists(dir_ / "printed")) << "--print-config trains nothing and writes no folder";
}

// every evaluation's checkpoint, for probes along the curve: each gives the figure eval.csv has for its step
TEST_F(Tools, KeptCheckpointsRepeatTheirEvaluations) {
  const fs::path out = dir_ / "kept";
  const Result r = run(std::string(GCP_TRAIN) + " --agent gcp2 --steps 600 --random-steps 300 --eval-every 300 --keep-checkpoints --out " +
                       out.string() + " --config " + (dir_ / "small.yaml").string());
  ASSERT_EQ(r.code, 0) << r.out;
  for (const char* f : {"0.bin", "300.bin", "600.bin"}) EXPECT_TRUE(fs::exists(out / "checkpoints" / f)) << f;
  EXPECT_EQ(gcp::core::readFile(out / "checkpoints" / "600.bin"), gcp::core::readFile(out / "checkpoint.bin"));
  EXPECT_EQ(gcp::core::comparable(out / "eval.csv"), gcp::core::comparable(dir_ / "run" / "eval.csv")) << "the same run either way";
  const Result e = run(std::string(GCP_EVAL) + " --run " + out.string() + " --checkpoint " + (out / "checkpoints" / "300.bin").string() +
                       " --out " + (dir_ / "kept_eval").string());
  ASSERT_EQ(e.code, 0) << e.out;
  std::ifstream in(out / "eval.csv");
  std::string line, at300;
  while (std::getline(in, line))
    if (line.rfind("300,", 0) == 0) at300 = line;
  const std::string sr = at300.substr(4, at300.find(',', 4) - 4);
  EXPECT_NE(e.out.find("success_rate: " + sr), std::string::npos) << e.out << " against " << at300;
}

TEST_F(Tools, TrainWritesTheRunFolder) {
  for (const char* f : {"config.yaml", "train.csv", "eval.csv", "checkpoint.bin", "best.bin", "meta.yaml"}) EXPECT_TRUE(fs::exists(dir_ / "run" / f)) << f;
  // what made the run and when
  const YAML::Node meta = YAML::LoadFile((dir_ / "run" / "meta.yaml").string());
  EXPECT_FALSE(meta["git"].as<std::string>().empty());
  EXPECT_EQ(meta["build"]["type"].as<std::string>(), "Release");
  EXPECT_NE(meta["build"]["flags"].as<std::string>().find("-O3"), std::string::npos);
  EXPECT_EQ(meta["threads"].as<int>(), 1);
  ASSERT_EQ(meta["sessions"].size(), 1u);
  EXPECT_NE(meta["sessions"][0]["command"].as<std::string>().find("gcp_train --agent gcp2 --steps 600"), std::string::npos);
  EXPECT_EQ(meta["sessions"][0]["end"].as<std::string>().size(), 20u) << "an ISO 8601 UTC time: 2026-12-15T12:00:00Z";
  std::ifstream in(dir_ / "run" / "eval.csv");
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "step,success_rate,mean_time_to_goal,mean_return,episodes,deterministic_success_rate,wall_time");
  std::string row;
  std::getline(in, row);
  const std::string kept = gcp::core::withoutWallClock(header + "\n" + row);  // the row less its wall_time
  const std::string r = kept.substr(kept.find('\n') + 1);
  EXPECT_EQ(r.substr(r.rfind(',', r.rfind(',') - 1)).substr(0, 4), ",50,") << row;  // 5 goals x 10 stochastic episodes
  EXPECT_EQ(row.size() - row.rfind(','), 21u) << "wall_time, UTC: " << row;
}

TEST_F(Tools, EvalRunsACaseFileAndPrintsSuccessRateLast) {
  const Result r = run(eval(writeFile("cases.csv", "start,goal\n0.75 1.75 0,5.25 1.75\n\"0.75 1.75 0\",1.75 2.6\n")));
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(lastLine(r.out).rfind("success_rate: ", 0), 0u) << r.out;
  std::ifstream res(dir_ / "run" / "eval_cases" / "results.csv");
  std::stringstream s;
  s << res.rdbuf();
  EXPECT_EQ(lines(s.str()), 21) << s.str();  // header + 2 cases x 10 episodes of the stochastic policy
  EXPECT_TRUE(fs::exists(dir_ / "run" / "eval_cases" / "trajectories.csv"));
  const Result d = run(eval(dir_ / "cases.csv") + " --deterministic --out " + (dir_ / "det").string());
  ASSERT_EQ(d.code, 0) << d.out;
  std::ifstream det(dir_ / "det" / "results.csv");
  std::stringstream t;
  t << det.rdbuf();
  EXPECT_EQ(lines(t.str()), 3) << t.str();  // header + 2 cases, once each: car and policy are deterministic
}

namespace {
/// The fields of eval.csv's last row and of its row with the highest success_rate (the latest on ties).
std::map<std::string, std::string> evalRow(const fs::path& file, bool best) {
  std::ifstream in(file);
  std::string header, line;
  std::getline(in, header);
  std::vector<std::string> names, chosen;
  std::stringstream hs(header);
  for (std::string f; std::getline(hs, f, ',');) names.push_back(f);
  double top = -1;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ls(line);
    for (std::string v; std::getline(ls, v, ',');) f.push_back(v);
    if (!best || std::stod(f[1]) >= top) {
      top = std::stod(f[1]);
      chosen = f;
    }
  }
  std::map<std::string, std::string> row;
  for (std::size_t i = 0; i < names.size() && i < chosen.size(); ++i) row[names[i]] = chosen[i];
  return row;
}
}  // namespace

TEST_F(Tools, EvalOfTheLatestAndTheBestCheckpointRepeatsTheRunsOwnEvaluations) {
  const fs::path runs = dir_ / "run";
  const std::string base = std::string(GCP_EVAL) + " --run " + runs.string() + " --out " + (dir_ / "again").string();
  for (const bool best : {false, true}) {
    const auto row = evalRow(runs / "eval.csv", best);
    const std::string ckpt = best ? " --checkpoint best" : "";
    Result r = run(base + ckpt);
    ASSERT_EQ(r.code, 0) << r.out;
    EXPECT_NE(r.out.find("(step " + row.at("step") + ")"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("stochastic (sampled actions), 10 episodes per case"), std::string::npos) << r.out;
    EXPECT_EQ(lastLine(r.out), "success_rate: " + row.at("success_rate")) << r.out;
    r = run(base + ckpt + " --deterministic");
    ASSERT_EQ(r.code, 0) << r.out;
    EXPECT_EQ(lastLine(r.out), "success_rate: " + row.at("deterministic_success_rate")) << r.out;
  }
  Result bad = run(base + " --deterministic=yes");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.out.find("--deterministic expects true or false (--deterministic alone: true), got 'yes'"), std::string::npos) << bad.out;
  // a boolean flag: alone, =false, or with true/false as the next word
  const Result off = run(base + " --deterministic=false");
  ASSERT_EQ(off.code, 0) << off.out;
  EXPECT_NE(off.out.find("stochastic (sampled actions)"), std::string::npos) << off.out;
  const Result spaced = run(base + " --deterministic true");
  ASSERT_EQ(spaced.code, 0) << spaced.out;
  EXPECT_NE(spaced.out.find("deterministic (tanh of the mean)"), std::string::npos) << spaced.out;
  fs::remove(runs / "best.bin.moved");
  fs::rename(runs / "best.bin", runs / "best.bin.moved");
  bad = run(base + " --checkpoint best");
  fs::rename(runs / "best.bin.moved", runs / "best.bin");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.out.find("best.bin does not exist"), std::string::npos) << bad.out;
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

TEST_F(Tools, ProbeShowsTheCriticOverAGridOfActionsAndRefusesWrongSizes) {
  const std::string probe = std::string(GCP_PROBE) + " --run " + (dir_ / "run").string();
  Result r = run(probe + " --obs '1.0 1.75 1 0' --ag '1.0 1.75' --bg '1.75 1.75' --fg '1.75 2.6' --grid 5");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("checkpoint step 600"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("min Q over actions (a from -1 to 1):"), std::string::npos) << r.out;
  EXPECT_EQ(lastLine(r.out).rfind("best grid action ", 0), 0u) << r.out;
  r = run(probe + " --obs '1.0 1.75' --ag '1.0 1.75' --bg '1.75 1.75'");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("--obs has 2 values, dubins_hallway observes 4"), std::string::npos) << r.out;
}
