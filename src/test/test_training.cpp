// Whole training runs at a CI budget: a fixed seed gives byte-identical eval.csv, the run folder is
// complete, and its checkpoint evaluates to the figure the run logged.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "gcp_core/env/registry.h"
#include "gcp_core/planner/planner.h"
#include "gcp_core/train/episode_driver.h"
#include "gcp_core/train/trainer.h"
#include "gcp_core/util/files.h"

using namespace gcp::core;
namespace fs = std::filesystem;

namespace {
TrainConfig tiny(const char* agent, std::uint64_t seed) {
  YAML::Node over;
  over["seed"] = seed;
  over["steps"] = 1500;
  over["random_steps"] = 500;
  over["eval_every"] = 500;
  over["sac"]["hidden"] = std::vector<int>{32, 32};
  over["sac"]["batch_size"] = 32;
  return TrainConfig::resolve("dubins_hallway", agent, over);
}

fs::path tmpdir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("gcp_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

/// The runs in folders A and B are the same: their evaluations and training rows but for the wall clock, their
/// checkpoints and value.csv byte for byte.
void expectSameRun(const fs::path& a, const fs::path& b) {
  EXPECT_EQ(gcp::core::comparable(a / "eval.csv"), gcp::core::comparable(b / "eval.csv")) << b;
  EXPECT_EQ(gcp::core::withoutWallClock(gcp::core::readFile(a / "train.csv")),
            gcp::core::withoutWallClock(gcp::core::readFile(b / "train.csv")))
      << b;
  for (const char* f : {"checkpoint.bin", "best.bin", "value.csv"})
    EXPECT_EQ(gcp::core::readFile(a / f), gcp::core::readFile(b / f)) << b << " " << f;
}
}  // namespace

TEST(Training, SameSeedGivesByteIdenticalEvalCsv) {
  for (const char* agent : {"gcp2", "sac_her_seq"}) {
    const fs::path a = tmpdir(std::string("a_") + agent), b = tmpdir(std::string("b_") + agent), c = tmpdir(std::string("c_") + agent);
    std::ostringstream log;
    Trainer(tiny(agent, 3)).run(a.string(), log);
    Trainer(tiny(agent, 3)).run(b.string(), log);
    Trainer(tiny(agent, 4)).run(c.string(), log);
    const std::string ea = gcp::core::readFile(a / "eval.csv");
    EXPECT_EQ(ea.rfind("step,success_rate,mean_time_to_goal,mean_return", 0), 0u);
    EXPECT_EQ(std::count(ea.begin(), ea.end(), '\n'), 5);  // header + steps 0, 500, 1000, 1500
    EXPECT_EQ(gcp::core::withoutWallClock(ea), gcp::core::comparable(b / "eval.csv")) << agent;
    EXPECT_EQ(gcp::core::readFile(a / "config.yaml"), gcp::core::readFile(b / "config.yaml"));
    EXPECT_EQ(gcp::core::readFile(a / "checkpoint.bin"), gcp::core::readFile(b / "checkpoint.bin"));
    // train.csv agrees except for the wall-clock column
    const auto strip = gcp::core::withoutWallClock;
    EXPECT_EQ(strip(gcp::core::readFile(a / "train.csv")), strip(gcp::core::readFile(b / "train.csv")));
    EXPECT_NE(strip(gcp::core::readFile(a / "train.csv")), strip(gcp::core::readFile(c / "train.csv")));  // the seed matters
    for (const auto& d : {a, b, c}) fs::remove_all(d);
  }
}

// A snapshot at every episode end (RunOptions::snapshot_seconds 0, the HER batch overlapped) and a stop asked for
// mid-episode (what gcp_train's SIGTERM handler does) leave the run unchanged: it stops at the next episode end with
// resume.bin written, and the resumed run is the uninterrupted one byte for byte.
TEST(Training, TimedSnapshotsAndAStopAtAnEpisodeEndLeaveTheRunUnchanged) {
  struct StopAt : TrainObserver {
    std::atomic<int>* flag = nullptr;
    long at = 0;
    void onStep(const TrainProgress& p) override {
      if (p.step == at) flag->store(15);
    }
  };
  const fs::path a = tmpdir("stop_a"), b = tmpdir("stop_b");
  std::ostringstream log_a, log_b;
  EXPECT_TRUE(Trainer(tiny("gcp2", 6)).run(a.string(), log_a));
  std::atomic<int> stop{0};
  StopAt at900;
  at900.flag = &stop;
  at900.at = 900;
  RunOptions o;
  o.snapshot_seconds = 0;
  o.overlap = RunOptions::Overlap::On;
  o.stop = &stop;
  o.observer = &at900;
  EXPECT_FALSE(Trainer(tiny("gcp2", 6)).run(b.string(), log_b, o));
  const std::string said = log_b.str();
  const auto at = said.find("stopped at step ");
  ASSERT_NE(at, std::string::npos) << said;
  const long stopped = std::stol(said.substr(at + 16));
  EXPECT_GT(stopped, 900);  // the episode under way at step 900 ends first: Dubins episodes are at most 50 steps
  EXPECT_LE(stopped, 950);
  EXPECT_NE(gcp::core::readFile(b / "meta.yaml").find("stopped: signal 15 at step " + std::to_string(stopped)),
            std::string::npos);
  const std::string evals = gcp::core::readFile(b / "eval.csv");
  EXPECT_EQ(std::count(evals.begin(), evals.end(), '\n'), 3);  // header, 0 and 500
  RunOptions resume;
  resume.resume = true;
  EXPECT_TRUE(Trainer(TrainConfig::fromYaml(YAML::LoadFile((b / "config.yaml").string()))).run(b.string(), log_b, resume));
  expectSameRun(a, b);
  for (const auto& d : {a, b}) fs::remove_all(d);
}

TEST(Training, CheckpointReproducesTheLastEvaluation) {
  const fs::path d = tmpdir("ckpt");
  std::ostringstream log;
  Trainer t(tiny("gcp2", 5));
  t.run(d.string(), log);
  EXPECT_NE(log.str().find("[gcp_train] step 1500/1500"), std::string::npos);
  for (const char* f : {"config.yaml", "train.csv", "eval.csv", "checkpoint.bin"}) EXPECT_TRUE(fs::exists(d / f)) << f;
  Trainer fresh(TrainConfig::fromYaml(YAML::LoadFile((d / "config.yaml").string())));
  EXPECT_EQ(loadCheckpoint((d / "checkpoint.bin").string(), fresh.sac()).step, 1500);
  const EvalSummary s = fresh.evaluateNow(1500, false), det = fresh.evaluateNow(1500, true);
  const std::string eval = gcp::core::comparable(d / "eval.csv");  // less wall_time
  const std::string last = eval.substr(eval.rfind("1500,"));
  std::ostringstream expect;
  expect << "1500," << s.success_rate << ",";
  EXPECT_EQ(last.rfind(expect.str(), 0), 0u) << last;
  std::ostringstream tail;
  tail << "," << s.episodes << "," << det.success_rate << "\n";
  EXPECT_EQ(s.episodes, 50);  // 5 goals x 10 episodes of the stochastic policy
  EXPECT_EQ(det.episodes, 5);  // once each: the car and the mean action are deterministic
  EXPECT_EQ(last.substr(last.size() - tail.str().size()), tail.str()) << last;
  // value.csv: one row per deterministic episode of each evaluation (0, 500, 1000, 1500 x 5 goals); the checkpoint
  // gives its last five rows again
  std::istringstream values(gcp::core::readFile(d / "value.csv"));
  std::string line;
  std::getline(values, line);
  EXPECT_EQ(line, "step,case,episode,value_s0,mc_return");
  std::vector<std::string> rows;
  while (std::getline(values, line)) rows.push_back(line);
  ASSERT_EQ(rows.size(), 20u);
  ASSERT_EQ(det.value0.size(), 5u);
  auto g6 = [](float v) {  // the files' number format
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", static_cast<double>(v));
    return std::string(buf);
  };
  for (int c = 0; c < 5; ++c) {
    EXPECT_EQ(rows[15 + c], "1500," + std::to_string(c) + ",0," + g6(det.value0[c]) + "," + g6(det.mc_return[c]));
    EXPECT_TRUE(std::isfinite(det.value0[c]));
    EXPECT_GE(det.mc_return[c], 0.f);  // GCP-2 on Dubins: at most its two conditioning goals pay before fg_0 ends it
    EXPECT_LE(det.mc_return[c], 2.f);
  }
  fs::remove_all(d);
}

// The value check of the paper's Figure 4(b) and 12: an episode's return counts the agent's rewards until the goal it
// was conditioned on at the start ends it, and its value is the critic's at the start.
TEST(Evaluation, ValueCheckReturnEndsAtTheStartsFinalGoal) {
  Trainer t(tiny("gcp2", 1));
  Env& env = t.evalEnv();
  const EvalCase first = env.evalCases()[0];
  const float th = first.start[2];
  EvalCase near = first;  // a goal 0.06 ahead: reached in the first step whatever the turn, which ends the episode
  near.goal = (Vector(2) << first.start[0] + 0.06f * std::cos(th), first.start[1] + 0.06f * std::sin(th)).finished();
  Rng rng(3);
  const EpisodeOutcome o = runEpisode(env, t.policy(), near, rng, true, true);
  EXPECT_TRUE(o.success);
  EXPECT_EQ(o.steps, 1);
  EXPECT_FLOAT_EQ(o.mc_return, 1.f);  // gamma^0 x 1, and nothing after the terminal
  ASSERT_EQ(o.trajectory.cols(), 1);
  EXPECT_EQ(o.value0, o.trajectory(o.trajectory.rows() - 1, 0));  // min Q of the first action, as recorded
  // 0.25 ahead: out of reach in one step (0.125), within 0.1 during the second whatever the turns (the tightest
  // turn, radius 0.4, passes 0.089 from it): one reward, discounted once
  EvalCase two = first;
  two.goal = (Vector(2) << first.start[0] + 0.25f * std::cos(th), first.start[1] + 0.25f * std::sin(th)).finished();
  const EpisodeOutcome o2 = runEpisode(env, t.policy(), two, rng, true, false);
  EXPECT_TRUE(o2.success);
  EXPECT_EQ(o2.steps, 2);
  EXPECT_FLOAT_EQ(o2.mc_return, t.config().sac.gamma);
  // the evaluation goals: nothing after fg_0's terminal counts, so an untrained GCP-2 earns at most its two goals
  for (const EvalCase& c : env.evalCases()) {
    const EpisodeOutcome e = runEpisode(env, t.policy(), c, rng, true, false);
    EXPECT_GE(e.mc_return, 0.f);
    EXPECT_LE(e.mc_return, 2.f);
    EXPECT_TRUE(std::isfinite(e.value0));
  }
}

// results.csv row by row: each episode is on disk once evaluate() has handed it on (an evaluation stopped part way
// keeps what it ran), and the rows are writeResults' bytes for the same outcomes.
TEST(Evaluation, ResultsCsvHoldsEachEpisodeAsItEnds) {
  Trainer t(tiny("gcp2", 2));
  Env& env = t.evalEnv();
  const fs::path d = tmpdir("results_csv");
  fs::create_directories(d);
  const std::vector<EvalCase> cases = env.evalCases();
  std::vector<EpisodeOutcome> kept;
  std::vector<long> lines_seen;  // results.csv's lines as each episode is handed on
  {
    ResultsCsv res((d / "results.csv").string(), cases, 2);
    Rng rng(5);
    const EvalSummary s = evaluate(env, t.policy(), cases, 2, rng, false, &kept, false, nullptr, [&](const EpisodeOutcome& o) {
      res.add(o);
      const std::string text = readFile((d / "results.csv").string());
      lines_seen.push_back(std::count(text.begin(), text.end(), '\n'));
    });
    EXPECT_EQ(s.episodes, static_cast<int>(2 * cases.size()));
    EXPECT_EQ(res.rows(), s.episodes);
    EXPECT_THROW(res.add(kept.front()), std::logic_error);  // one more than the cases hold
  }
  ASSERT_EQ(lines_seen.size(), 2 * cases.size());
  for (std::size_t i = 0; i < lines_seen.size(); ++i)
    EXPECT_EQ(lines_seen[i], static_cast<long>(i) + 2) << "episode " << i;  // header + i+1
  writeResults((d / "whole.csv").string(), cases, 2, kept);
  EXPECT_EQ(readFile((d / "results.csv").string()), readFile((d / "whole.csv").string()));
  EXPECT_THROW(ResultsCsv((d / "no_such_folder" / "r.csv").string(), cases, 2), UsageError);
  fs::remove_all(d);
}

namespace {
/// A simulator apart from the trainer: its own Env, drawing with a copy of the trainer's stream that it hands back
/// (as sim_node does), stepped only when the trainer collects the result (as sim_node is, while the trainer updates).
class DeferredSource : public StepSource {
 public:
  explicit DeferredSource(const TrainConfig& c) : env_(makeEnv(c.env_config)) {}
  EpisodeStart reset(Rng& draw) override {
    Rng copy = draw;
    env_->reset(copy);
    draw = copy;
    return {env_->observation(), env_->achievedGoal(), env_->envGoal()};
  }
  EpisodeStart resetTo(const EvalCase& c) override {
    env_->resetTo(c.start, c.goal);
    return {env_->observation(), env_->achievedGoal(), env_->envGoal()};
  }
  void begin(const Vector& a) override { action_ = a; }
  StepResult finish() override {
    ++steps;
    return env_->step(action_);
  }
  long steps = 0;

 private:
  std::unique_ptr<Env> env_;
  Vector action_;
};

struct Counter : TrainObserver {
  void onStep(const TrainProgress& p) override {
    ++calls;
    last = p;
  }
  void onSwitch(const GoalSwitch& sw) override {
    ++switches;
    plan_left_ok = plan_left_ok && sw.plan_left >= 1;
  }
  long calls = 0, switches = 0;
  bool plan_left_ok = true;
  TrainProgress last;
};
}  // namespace

// The seam sim_node trains through: an external simulator gives the run the in-process trainer gives.
TEST(Training, ExternalStepSourceGivesTheSameRunAndTransitions) {
  const fs::path a = tmpdir("local"), b = tmpdir("external");
  std::ostringstream log;
  RunOptions with_transitions;
  with_transitions.transitions = true;
  Trainer(tiny("gcp2", 6)).run(a.string(), log, with_transitions);

  const TrainConfig cfg = tiny("gcp2", 6);
  DeferredSource sim(cfg);
  Counter obs;
  RunOptions opt;
  opt.source = &sim;
  opt.observer = &obs;
  opt.transitions = true;
  opt.log_prefix = "agent_node";
  Trainer(cfg).run(b.string(), log, opt);

  const std::string ta = gcp::core::readFile(a / "transitions.csv");
  // header + one row per stored step: all 1500 but the repeats of a stuck car's step (absorbing_once, Dubins' default)
  const auto rows = std::count(ta.begin(), ta.end(), '\n') - 1;
  EXPECT_LT(rows, 1500);
  EXPECT_GT(rows, 300);
  EXPECT_EQ(ta, gcp::core::readFile(b / "transitions.csv"));
  EXPECT_EQ(gcp::core::comparable(a / "eval.csv"), gcp::core::comparable(b / "eval.csv"));
  EXPECT_EQ(gcp::core::readFile(a / "checkpoint.bin"), gcp::core::readFile(b / "checkpoint.bin"));  // the learner ends in the same state
  EXPECT_EQ(sim.steps, 1500);
  EXPECT_EQ(obs.calls, 1500);
  EXPECT_EQ(obs.last.step, 1500);
  EXPECT_GT(obs.switches, 0);
  EXPECT_EQ(obs.switches, obs.last.goal_switches);
  EXPECT_TRUE(obs.plan_left_ok);
  EXPECT_GT(obs.last.episodes, 1500 / 50 - 1);
  EXPECT_NE(log.str().find("[agent_node] step 1500/1500"), std::string::npos);
  // train.csv: header and one row per 1000 steps
  const std::string tr = gcp::core::readFile(b / "train.csv");
  EXPECT_EQ(std::count(tr.begin(), tr.end(), '\n'), 2);
  // resumed once complete (agent_node relaunched with resume auto): nothing runs, and the observer hears the run's end
  Counter again;
  opt.observer = &again;
  opt.resume = true;
  Trainer(TrainConfig::fromYaml(YAML::LoadFile((b / "config.yaml").string()))).run(b.string(), log, opt);
  EXPECT_EQ(again.calls, 1);
  EXPECT_EQ(again.last.step, 1500);
  EXPECT_EQ(again.last.steps, 1500);
  EXPECT_EQ(again.last.episodes, obs.last.episodes);
  EXPECT_EQ(again.last.goal_switches, obs.last.goal_switches);
  EXPECT_EQ(again.last.success_rate, obs.last.success_rate);
  EXPECT_EQ(again.switches, 0);
  for (const auto& d : {a, b}) fs::remove_all(d);
}

namespace {
/// DeferredSource whose simulator stops once: its step `lose_step` (counted over the run) or, from step
/// `lose_reset` on, its next reset throws SourceLost, as RosSim does when sim_node stops. With `stop` the stop is
/// asked for first: roslaunch signals the agent and sim_node at once.
class StoppingSource : public DeferredSource {
 public:
  using DeferredSource::DeferredSource;
  EpisodeStart reset(Rng& draw) override {
    if (lose_reset >= 0 && steps >= lose_reset && !lost) lose("no reset");
    return DeferredSource::reset(draw);
  }
  StepResult finish() override {
    if (steps == lose_step && !lost) lose("no state");
    return DeferredSource::finish();
  }
  long lose_step = -1, lose_reset = -1;
  std::atomic<int>* stop = nullptr;
  bool lost = false;

 private:
  void lose(const std::string& what) {
    lost = true;
    if (stop != nullptr) stop->store(2);
    throw SourceLost(what);
  }
};
}  // namespace

// agent_node stopped with its simulator (roslaunch's Ctrl-C): the episode in progress is dropped, as any lost
// episode is, and the run stops there with resume.bin written instead of waiting for a simulator that is gone; the
// resumed run is the one that dropped the episode and went on, byte for byte. A reset that fails once the stop is
// asked for (the agent waited for a sim_node that is gone) stops it at the episode end before: resumed, it is the
// run that lost nothing.
TEST(Training, AStopWhoseSimulatorStopsTooEndsWhereTheRunCanResume) {
  const fs::path a = tmpdir("drop_a"), b = tmpdir("drop_b"), c = tmpdir("drop_c"), plain = tmpdir("drop_plain");
  const TrainConfig cfg = tiny("gcp2", 6);
  std::ostringstream log;
  RunOptions opt;
  opt.overlap = RunOptions::Overlap::On;  // the prefetched HER batch of the dropped step is given back too
  auto run = [&](const fs::path& dir, StepSource& src, std::atomic<int>* stop, bool resume) {
    RunOptions o = opt;
    o.source = &src;
    o.stop = stop;
    o.resume = resume;
    return Trainer(resume ? TrainConfig::fromYaml(YAML::LoadFile((dir / "config.yaml").string())) : cfg)
        .run(dir.string(), log, o);
  };
  StoppingSource lost_a(cfg);  // the simulator lost mid-episode at step 700, no stop: the run drops the episode and goes on
  lost_a.lose_step = 700;
  EXPECT_TRUE(run(a, lost_a, nullptr, false));
  EXPECT_NE(log.str().find("warning: no state at step 700; the episode in progress is dropped"), std::string::npos) << log.str();

  std::atomic<int> stop_b{0};  // the same with the stop asked for: the run ends at once, at step 700
  StoppingSource lost_b(cfg);
  lost_b.lose_step = 700;
  lost_b.stop = &stop_b;
  log.str("");
  EXPECT_FALSE(run(b, lost_b, &stop_b, false));
  EXPECT_NE(log.str().find("stopped at step 700/1500 (signal 2), the episode in progress dropped (no state)"), std::string::npos)
      << log.str();
  EXPECT_EQ(log.str().find("warning: no state"), std::string::npos);  // a stop, not a lost simulator to wait for
  EXPECT_NE(gcp::core::readFile(b / "meta.yaml").find("stopped: signal 2 at step 700"), std::string::npos);
  DeferredSource back_b(cfg);
  EXPECT_TRUE(run(b, back_b, nullptr, true));

  std::atomic<int> stop_c{0};  // a reset after step 1000 fails with the stop asked for
  StoppingSource lost_c(cfg);
  lost_c.lose_reset = 1000;
  lost_c.stop = &stop_c;
  log.str("");
  EXPECT_FALSE(run(c, lost_c, &stop_c, false));
  const std::string said = log.str();
  const auto at = said.find("stopped at step ");
  ASSERT_NE(at, std::string::npos) << said;
  const long stopped = std::stol(said.substr(at + 16));
  EXPECT_GE(stopped, 1000);
  EXPECT_LE(stopped, 1050);  // the first episode end from 1000 on: Dubins episodes are at most 50 steps
  EXPECT_NE(said.find("(signal 2), at an episode end (no reset)"), std::string::npos) << said;
  DeferredSource back_c(cfg);
  EXPECT_TRUE(run(c, back_c, nullptr, true));
  DeferredSource whole(cfg);
  EXPECT_TRUE(run(plain, whole, nullptr, false));

  expectSameRun(a, b);
  expectSameRun(plain, c);
  EXPECT_NE(gcp::core::readFile(a / "checkpoint.bin"), gcp::core::readFile(plain / "checkpoint.bin"));  // the drop matters
  for (const auto& d : {a, b, c, plain}) fs::remove_all(d);
}

TEST(Training, RedrawBehindStartsLeavesNoEpisodeStartingWithItsFirstGoalBehindTheCar) {
  // Dubins' random training starts: about a third have the plan's first goal behind the car (issue 10, section 14);
  // with redraw_behind_starts (Dubins' default) none is kept, and the run stays the same for a seed
  const auto rules = makeEnv(loadEnvConfig("dubins_hallway"));
  auto behind_share = [&rules](const fs::path& dir) {
    std::ifstream in(dir / "transitions.csv");
    std::string line;
    std::getline(in, line);
    int episodes = 0, behind = 0;
    while (std::getline(in, line)) {
      std::vector<std::string> f;
      std::stringstream ss(line);
      for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
      if (f[2] != "0") continue;  // the first stored step of an episode
      std::istringstream obs(f[3]), bg(f[5]);
      Vector o(4), g(2);
      obs >> o[0] >> o[1] >> o[2] >> o[3];
      bg >> g[0] >> g[1];
      ++episodes;
      behind += !rules->goalAhead(o, g);
    }
    return std::make_pair(episodes, behind);
  };
  RunOptions opt;
  opt.transitions = true;
  std::ostringstream log;
  const fs::path plain = tmpdir("behind_plain"), a = tmpdir("behind_a"), b = tmpdir("behind_b");
  TrainConfig uniform = tiny("gcp2", 4);
  uniform.redraw_behind_starts = false;
  Trainer(uniform).run(plain.string(), log, opt);
  const TrainConfig redraw = tiny("gcp2", 4);
  ASSERT_TRUE(redraw.redraw_behind_starts);
  Trainer(redraw).run(a.string(), log, opt);
  Trainer(redraw).run(b.string(), log, opt);
  const auto [n_plain, behind_plain] = behind_share(plain);
  const auto [n, behind] = behind_share(a);
  EXPECT_GT(n_plain, 25);
  EXPECT_GT(behind_plain, n_plain / 6) << behind_plain << " of " << n_plain;
  EXPECT_GT(n, 25);
  EXPECT_EQ(behind, 0) << behind << " of " << n;
  EXPECT_EQ(gcp::core::readFile(a / "transitions.csv"), gcp::core::readFile(b / "transitions.csv"));
  for (const auto& d : {plain, a, b}) fs::remove_all(d);
}

TEST(Training, EveryEnvironmentTrainsAndEvaluatesTheSameForASeed) {
  for (const char* env : {"snake_maze5", "gc_cartpole", "gc_humanoid_walk"}) {
    YAML::Node over;
    over["seed"] = 2;
    over["steps"] = 400;
    over["random_steps"] = 200;
    over["eval_every"] = 200;
    over["eval_episodes"] = 2;
    over["sac"]["hidden"] = std::vector<int>{32, 32};
    over["sac"]["batch_size"] = 32;
    const TrainConfig cfg = TrainConfig::resolve(env, "gcp2", over);
    const fs::path a = tmpdir(std::string("ea_") + env), b = tmpdir(std::string("eb_") + env);
    std::ostringstream log;
    Trainer(cfg).run(a.string(), log);
    Trainer(cfg).run(b.string(), log);
    const std::string ea = gcp::core::readFile(a / "eval.csv");
    EXPECT_EQ(std::count(ea.begin(), ea.end(), '\n'), 4) << env;  // header + steps 0, 200, 400
    EXPECT_EQ(gcp::core::withoutWallClock(ea), gcp::core::comparable(b / "eval.csv")) << env;
    EXPECT_EQ(gcp::core::readFile(a / "checkpoint.bin"), gcp::core::readFile(b / "checkpoint.bin")) << env;
    if (std::string(env) == "gc_humanoid_walk") {
      // an untrained humanoid falls in every evaluation episode: each return holds the fall reward
      std::stringstream in(ea);
      std::string line;
      std::getline(in, line);
      while (std::getline(in, line)) {
        const auto f3 = line.find(',', line.find(',', line.find(',') + 1) + 1);
        EXPECT_LE(std::stod(line.substr(f3 + 1)), -9.0) << line;
      }
    }
    for (const auto& d : {a, b}) fs::remove_all(d);
  }
}

namespace {
/// The environment's own planner, refusing every query that starts in the band 2.4 < x < 3.1 of the hallway.
class RefusingPlanner : public Planner {
 public:
  explicit RefusingPlanner(std::unique_ptr<Planner> inner, float lo = 2.4f, float hi = 3.1f) : inner_(std::move(inner)), lo_(lo), hi_(hi) {}
  int goalDim() const override { return inner_->goalDim(); }
  PlanResult plan(const Eigen::Ref<const Vector>& from, const Eigen::Ref<const Vector>& goal) const override {
    if (from[0] > lo_ && from[0] < hi_) {
      PlanResult r;
      r.message = "x " + std::to_string(from[0]) + " is in the refused band";
      return r;
    }
    return inner_->plan(from, goal);
  }

 private:
  std::unique_ptr<Planner> inner_;
  float lo_, hi_;
};

/// Sum of train.csv's planner_refusals column.
long refusalsIn(const std::string& csv) {
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  const std::string head = line.substr(0, line.find("planner_refusals"));
  const long col = std::count(head.begin(), head.end(), ',');
  long sum = 0;
  while (std::getline(in, line)) {
    std::istringstream f(line);
    std::string v;
    for (long k = 0; k <= col; ++k) std::getline(f, v, ',');
    sum += std::stol(v);
  }
  return sum;
}
}  // namespace

TEST(Training, PlannerRefusalsAreCountedLoggedOncePerKindAndSurvived) {
  TrainConfig cfg = tiny("gcp2", 5);
  cfg.steps = 3000;
  const auto env = makeEnv(cfg.env_config);
  const fs::path d = tmpdir("refusals");
  std::ostringstream log;
  Trainer(cfg, std::make_unique<RefusingPlanner>(makePlanner(cfg.env_config, *env))).run(d.string(), log);
  const std::string text = log.str();
  EXPECT_NE(text.find("[gcp_train] step 3000/3000"), std::string::npos) << text;  // the run finished its budget
  // (a refusal while acting ends the episode: EpisodeDriver's test below)
  for (const std::string kind : {"a training episode's start (another is drawn)", "HER's bg' (the sample is dropped from its batch)"}) {
    const std::string line = "warning: the planner refused " + kind + ": ";
    const auto at = text.find(line);
    ASSERT_NE(at, std::string::npos) << kind << "\n" << text;
    EXPECT_EQ(text.find(line, at + 1), std::string::npos) << kind << " logged more than once";
    EXPECT_NE(text.find("is in the refused band", at), std::string::npos);
  }
  EXPECT_GT(refusalsIn(gcp::core::readFile(d / "train.csv")), 10);
  fs::remove_all(d);
}

TEST(EpisodeDriver, ARefusedReplanEndsTheEpisodeAsATruncatedFailure) {
  // the car drives straight along the hallway from the evaluation start; its first goal is junction A (1.75, 1.75),
  // where the replan is refused
  const TrainConfig cfg = tiny("gcp2", 0);
  auto env = makeEnv(cfg.env_config);
  const RefusingPlanner planner(makePlanner(cfg.env_config, *env), 1.6f, 1.9f);
  LocalStepSource source(*env);
  EpisodeDriver d(source, *env, planner, AgentSpec::parse("gcp2"));
  d.resetTo(env->evalCases().back());  // (5.25, 1.75): straight on
  int steps = 0;
  while (!d.ended() && steps < env->maxEpisodeSteps()) {
    d.send(Vector::Zero(1));
    const StepResult& r = d.receive();
    ++steps;
    if (d.ended()) {
      EXPECT_TRUE(r.truncated);
      EXPECT_FALSE(r.terminal);
    }
  }
  EXPECT_LT(steps, 20);  // ended at the junction, not at the step limit
  EXPECT_NE(d.refusal().find("is in the refused band"), std::string::npos) << d.refusal();
  EXPECT_FALSE(d.switched());
}

TEST(Training, TargetClipsThatCannotBindAreNamedInTheLog) {
  // EpisodeBuffer clips two-goal agents' targets in goal-terminal environments only; elsewhere the run says so
  const auto logOf = [](const char* env, const char* agent, const char* key) {
    YAML::Node over;
    over["steps"] = 100;
    over["random_steps"] = 100;
    over["eval_every"] = 100;
    over["sac"]["hidden"] = std::vector<int>{8};
    over["her"][key] = true;
    const fs::path d = tmpdir(std::string("clips_") + env + agent);
    std::ostringstream log;
    Trainer(TrainConfig::resolve(env, agent, over)).run(d.string(), log);
    fs::remove_all(d);
    return log.str();
  };
  const std::string single = logOf("dubins_hallway", "sac_her", "clip_final");
  EXPECT_NE(single.find("warning: her.clip_final binds two-goal agents (gcpN, gcp_final) only; sac_her trains with its "
                        "targets unclipped"),
            std::string::npos)
      << single;
  const std::string cartpole = logOf("gc_cartpole", "gcp2", "clip_all");
  EXPECT_NE(cartpole.find("warning: her.clip_all binds goal-terminal environments only; on gc_cartpole"), std::string::npos)
      << cartpole;
  const std::string bound = logOf("dubins_hallway", "gcp2", "clip_all");
  EXPECT_EQ(bound.find("warning"), std::string::npos) << bound;
}
