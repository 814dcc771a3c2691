// Two-goal HER at sample time (Alg. 2): relabelled goals are achieved goals of future states with
// k1 <= k2, bg' is recomputed with the planner in one batched call, reward and terminal are recomputed
// for the goals actually used, and the ablation switches relabel only what they name.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "dubins_fixture.h"
#include "gcp_core/agent/goal_tracker.h"
#include "gcp_core/replay/episode_buffer.h"

using namespace gcp::core;

namespace {
/// Planner wrapper that counts batched calls and queries.
class CountingPlanner : public Planner {
 public:
  explicit CountingPlanner(const Planner& p) : inner_(p) {}
  int goalDim() const override { return inner_.goalDim(); }
  PlanResult plan(const Eigen::Ref<const Vector>& a, const Eigen::Ref<const Vector>& b) const override { return inner_.plan(a, b); }
  Matrix firstGoals(const Matrix& from, const Matrix& finals) const override {
    ++calls;
    queries += static_cast<int>(from.cols());
    return Planner::firstGoals(from, finals);
  }
  mutable int calls = 0, queries = 0;

 private:
  const Planner& inner_;
};

struct Fixture : test::DubinsFixture {
  CountingPlanner counting{*planner};

  /// A straight drive down the hallway from cell (1.5, 3.5) towards the far end, acting as `agent`.
  Episode drive(const char* agent, int steps) { return driveFrom(pose(1.5f, 3.5f, 0.f), at(10.5f, 3.5f), agent, steps); }
  /// A straight drive from `start` (x y theta) with `goal` as the environment's goal.
  Episode driveFrom(const Vector& start, const Vector& goal, const char* agent, int steps, bool absorbing_once = false) {
    env.resetTo(start, goal);
    GoalTracker t(counting, AgentSpec::parse(agent));
    t.reset(env.achievedGoal(), env.envGoal());
    EpisodeWriter w(absorbing_once);
    w.begin(env.observation(), env.achievedGoal(), env.envGoal());
    for (int i = 0; i < steps; ++i) {
      const Vector bg = t.storedBg(), fg = AgentSpec::parse(agent).twoGoals() ? t.fg() : bg;
      const StepResult r = env.step(Vector::Zero(1));
      w.add(Vector::Zero(1), bg, fg, r, env.achievedGoal());
      if (r.terminal) break;
      t.update(env, r);
    }
    return w.finish();
  }

  /// A buffer for `agent` holding one 20-step drive, sampled once: n transitions with seed `seed`.
  SacBatch sampleDrive(const char* agent, const char* mode, float prob, std::uint64_t seed, int n, SampledGoals* g) {
    buf = std::make_unique<EpisodeBuffer>(1000, env, counting, AgentSpec::parse(agent), HerConfig::parse(mode, prob));
    buf->add(drive(agent, 20));
    inputs = std::make_unique<InputBuilder>(env, AgentSpec::parse(agent).twoGoals());
    Rng rng(seed);
    counting.calls = counting.queries = 0;
    return buf->sample(n, *inputs, rng, g);
  }
  std::unique_ptr<EpisodeBuffer> buf;
  std::unique_ptr<InputBuilder> inputs;
};

/// Index k of the state whose achieved goal equals g, or -1.
int stateIndex(const EpisodeView& ep, const Vector& g) {
  for (int k = 0; k <= ep.length(); ++k)
    if ((ep.ag.col(k) - g).norm() < 1e-6) return k;
  return -1;
}
}  // namespace

TEST(TwoGoalHer, RelabelsWithOrderedFutureAchievedGoals) {
  Fixture f;
  SampledGoals g;
  f.sampleDrive("gcp2", "both", 1.0f, 3, 256, &g);
  const EpisodeView ep = f.buf->episode(0);
  for (int i = 0; i < 256; ++i) {
    ASSERT_TRUE(g.relabelled[i]);
    const int k1 = stateIndex(ep, g.bg.col(i)), k2 = stateIndex(ep, g.fg.col(i));
    ASSERT_GE(k1, 0);
    ASSERT_GE(k2, 0);
    EXPECT_GT(k1, g.step[i]);
    EXPECT_LE(k1, k2);
    EXPECT_LE(k2, ep.length());
  }
}

TEST(TwoGoalHer, RecomputesRewardTerminalAndNextBgWithOneBatchedPlannerCall) {
  Fixture f;
  SampledGoals g;
  const SacBatch b = f.sampleDrive("gcp2", "both", 0.8f, 4, 256, &g);
  const EpisodeView ep = f.buf->episode(0);
  int reached = 0, relabelled = 0;
  for (int i = 0; i < 256; ++i) {
    const auto path = ep.path(g.step[i]);
    const bool hit_bg = f.env.reached(path, g.bg.col(i)), hit_fg = f.env.reached(path, g.fg.col(i));
    EXPECT_EQ(b.reward[i], hit_bg ? 1.f : 0.f);
    EXPECT_EQ(b.terminal[i], hit_fg ? 1.f : 0.f);  // T(fg) for the conditioning fg, not the env's own end
    if (hit_bg && !hit_fg) {
      ++reached;
      const PlanResult p = f.planner->plan(ep.ag.col(g.step[i] + 1), g.fg.col(i));  // eq. 5
      EXPECT_LT((g.next_bg.col(i) - p.goals.col(0)).norm(), 1e-6);
    } else {
      EXPECT_EQ((g.next_bg.col(i) - g.bg.col(i)).norm(), 0.f);
    }
    relabelled += g.relabelled[i];
  }
  EXPECT_GT(reached, 10);
  EXPECT_EQ(f.counting.calls, 1);
  EXPECT_EQ(f.counting.queries, reached);
  EXPECT_NEAR(relabelled / 256.0, 0.8, 0.08);
  // the next input carries bg': its goal block differs from the input's exactly where bg switched
  for (int i = 0; i < 256; ++i) {
    const bool switched = (g.next_bg.col(i) - g.bg.col(i)).norm() > 0;
    EXPECT_EQ((b.next_input.block(4, i, 2, 1) - b.input.block(4, i, 2, 1)).norm() > 0, switched);
  }
}

TEST(TwoGoalHer, NStepTargetsSumTheRelabelledRewardsWithTheGoalSwitchesInside) {
  Fixture f;
  for (const int n : {1, 4}) {
    HerConfig her = HerConfig::parse("both", 0.8f);
    her.n_step = n;
    her.gamma = 0.9f;
    EpisodeBuffer buf(1000, f.env, f.counting, AgentSpec::parse("gcp2"), her);
    buf.add(f.drive("gcp2", 20));
    const EpisodeView ep = buf.episode(0);
    InputBuilder inputs(f.env, true);
    Rng rng(21);
    SampledGoals g;
    const SacBatch b = buf.sample(400, inputs, rng, &g);
    EXPECT_EQ(b.discount.size(), n == 1 ? 0 : 400);
    int full = 0, inner_switches = 0;
    for (int i = 0; i < 400; ++i) {
      // the definition, step by step: reward of bg_k, bg switched by eq. 5 on reaching it, stop at T(fg) or the end
      Vector bgk = g.bg.col(i);
      float ret = 0.f, disc = 1.f;
      int k = g.step[i];
      bool term = false;
      for (int m = 1;; ++m, ++k) {
        const bool hit = f.env.reached(ep.path(k), bgk);
        ret += disc * (hit ? 1.f : 0.f);
        disc *= 0.9f;
        term = f.env.reached(ep.path(k), g.fg.col(i));
        if (term || m == n || k + 1 == ep.length()) break;
        if (hit) {
          bgk = f.planner->plan(ep.ag.col(k + 1), g.fg.col(i)).goals.col(0);
          ++inner_switches;
        }
      }
      EXPECT_FLOAT_EQ(b.reward[i], ret) << i;
      EXPECT_EQ(b.terminal[i], term ? 1.f : 0.f) << i;
      EXPECT_EQ(g.next_step[i], k + 1) << i;
      if (n > 1) {
        EXPECT_FLOAT_EQ(b.discount[i], disc) << i;
      }
      full += g.next_step[i] - g.step[i] == n;
      // the next input is that of the state the target bootstraps from
      EXPECT_LT((b.next_input.block(0, i, 4, 1) - inputs.build(ep.obs.col(k + 1), ep.ag.col(k + 1), g.next_bg.col(i), g.fg.col(i)).head(4)).norm(), 1e-6);
    }
    EXPECT_GT(full, 100) << n;
    if (n > 1) {
      EXPECT_GT(inner_switches, 5);  // windows that pass a goal and go on towards the next
    }
  }
}

TEST(TwoGoalHer, AblationsRelabelOnlyWhatTheyName) {
  Fixture f;
  for (const char* mode : {"bg_only", "fg_only", "none"}) {
    SampledGoals g;
    f.sampleDrive("gcp2", mode, 1.0f, 5, 128, &g);
    const EpisodeView ep = f.buf->episode(0);
    int bg_changed = 0, fg_changed = 0;
    for (int i = 0; i < 128; ++i) {
      bg_changed += (g.bg.col(i) - ep.bg.col(g.step[i])).norm() > 1e-6;
      fg_changed += (g.fg.col(i) - ep.fg.col(g.step[i])).norm() > 1e-6;
    }
    const std::string m = mode;
    EXPECT_EQ(bg_changed > 0, m == "bg_only") << mode;
    EXPECT_EQ(fg_changed > 0, m == "fg_only") << mode;
  }
}

TEST(TwoGoalHer, AblationAgentsRelabelOnlyTheGoalTheirNameKeeps) {
  Fixture f;
  for (const char* agent : {"gcp2_no_bg_her", "gcp2_no_fg_her"}) {
    SampledGoals g;
    f.sampleDrive(agent, "both", 1.0f, 5, 128, &g);
    const EpisodeView ep = f.buf->episode(0);
    int bg_changed = 0, fg_changed = 0;
    for (int i = 0; i < 128; ++i) {
      bg_changed += (g.bg.col(i) - ep.bg.col(g.step[i])).norm() > 1e-6;
      fg_changed += (g.fg.col(i) - ep.fg.col(g.step[i])).norm() > 1e-6;
    }
    const bool no_bg = std::string(agent) == "gcp2_no_bg_her";
    EXPECT_EQ(bg_changed > 0, !no_bg) << agent;  // w/o bg: bg stays the stored one
    EXPECT_EQ(fg_changed > 0, no_bg) << agent;   // w/o fg: fg stays the stored one
  }
}

TEST(SingleGoalHer, MyopicAgentLearnsTheStandardGcMdp) {
  Fixture f;
  SampledGoals g;
  const SacBatch b = f.sampleDrive("sac_her_seq", "both", 0.8f, 6, 256, &g);
  const EpisodeView ep = f.buf->episode(0);
  for (int i = 0; i < 256; ++i) {
    const bool hit = f.env.reached(ep.path(g.step[i]), g.bg.col(i));
    EXPECT_EQ(b.reward[i], hit ? 1.f : 0.f);
    EXPECT_EQ(b.terminal[i], hit ? 1.f : 0.f);  // reaching its goal is terminal in its loss
    EXPECT_EQ((g.next_bg.col(i) - g.bg.col(i)).norm(), 0.f);  // the goal is fixed
  }
  EXPECT_EQ(f.counting.calls, 0);
  EXPECT_EQ(b.input.rows(), 8);
}

TEST(EpisodeBufferTest, DropsOldestEpisodesBeyondCapacity) {
  Fixture f;
  EpisodeBuffer buf(50, f.env, f.counting, AgentSpec::parse("gcp2"), HerConfig{});
  for (int i = 0; i < 4; ++i) buf.add(f.drive("gcp2", 20));
  EXPECT_EQ(buf.transitions(), 40);
  EXPECT_EQ(buf.episodes(), 2u);
  InputBuilder in(f.env, true);
  Rng rng(7);
  EXPECT_NO_THROW(buf.sample(64, in, rng));
}

TEST(EpisodeBufferTest, SamplesTransitionsUniformlyOrAnEpisodeFirstAsThePaperDoes) {
  Fixture f;
  for (const bool episode_first : {false, true}) {
    HerConfig her = HerConfig::parse("none", 0.f);
    her.episode_first = episode_first;
    EpisodeBuffer buf(1000, f.env, f.counting, AgentSpec::parse("gcp2"), her);
    buf.add(f.drive("gcp2", 2));   // a short episode: 2 of 20 transitions
    buf.add(f.drive("gcp2", 18));  // a long one
    InputBuilder inputs(f.env, true);
    Rng rng(5);
    SampledGoals g;
    buf.sample(4000, inputs, rng, &g);
    const double short_share = std::count(g.episode.begin(), g.episode.end(), 0) / 4000.0;
    // uniform over transitions: 2 / 20; an episode first: 1 / 2
    EXPECT_NEAR(short_share, episode_first ? 0.5 : 0.1, 0.03) << "episode_first " << episode_first;
    for (std::size_t i = 0; i < g.step.size(); ++i) ASSERT_LT(g.step[i], buf.episode(g.episode[i]).length());
  }
}

TEST(TwoGoalHer, AbsorbingStatesEndTheTargetOnlyWhenAsked) {
  Fixture f;
  // from (9.5, 3.5) straight on: the car hits the hallway's end wall after 6 steps and stays stuck; goal up a branch
  const Episode ep = f.driveFrom(f.pose(9.5f, 3.5f, 0.f), f.at(3.5f, 5.2f), "gcp2", 20);
  ASSERT_EQ(ep.length(), 20);
  int stuck_steps = 0;
  for (int t = 0; t < ep.length(); ++t) stuck_steps += ep.absorbingAfter(t);
  EXPECT_GE(stuck_steps, 12);
  EXPECT_LE(stuck_steps, 16);
  EXPECT_FALSE(ep.absorbingAfter(0));
  EXPECT_TRUE(ep.absorbingAfter(ep.length() - 1));
  InputBuilder inputs(f.env, true);
  for (const bool on : {false, true}) {
    HerConfig her = HerConfig::parse("both", 0.8f);
    her.absorbing_terminal = on;
    EpisodeBuffer buf(1000, f.env, f.counting, AgentSpec::parse("gcp2"), her);
    buf.add(ep);
    Rng rng(11);
    SampledGoals g;
    const SacBatch b = buf.sample(1000, inputs, rng, &g);
    int absorbing_samples = 0, ended = 0;
    for (int i = 0; i < 1000; ++i) {
      const int t = g.step[i];
      const bool fg_reached = f.env.reached(ep.path(t), g.fg.col(i));
      EXPECT_FLOAT_EQ(b.reward[i], f.env.reached(ep.path(t), g.bg.col(i)) ? 1.f : 0.f) << i;
      if (ep.absorbingAfter(t)) {
        ++absorbing_samples;
        ended += b.terminal[i] == 1.f && !fg_reached;
        EXPECT_EQ(b.terminal[i], (on || fg_reached) ? 1.f : 0.f) << "step " << t << " on " << on;
      } else {
        EXPECT_EQ(b.terminal[i], fg_reached ? 1.f : 0.f) << "step " << t << " on " << on;
      }
    }
    EXPECT_GT(absorbing_samples, 500);
    // relabelled goals at the stuck position are reached there; the environment's goal is not
    if (on) EXPECT_GT(ended, 50); else EXPECT_EQ(ended, 0);
  }
}

TEST(TwoGoalHer, AbsorbingOnceStoresTheCrashAndNotItsRepeats) {
  Fixture f;
  const Episode all = f.driveFrom(f.pose(9.5f, 3.5f, 0.f), f.at(3.5f, 5.2f), "gcp2", 20);
  const Episode once = f.driveFrom(f.pose(9.5f, 3.5f, 0.f), f.at(3.5f, 5.2f), "gcp2", 20, true);
  int first = 0;
  while (!all.absorbingAfter(first)) ++first;
  ASSERT_LT(first, 10);  // the car is stuck well before step 20
  ASSERT_EQ(once.length(), first + 1);  // the steps up to the crash, the crash itself, nothing after
  EXPECT_TRUE(once.absorbingAfter(first));
  for (int t = 0; t < first; ++t) EXPECT_FALSE(once.absorbingAfter(t)) << t;
  EXPECT_EQ(once.obs, all.obs.leftCols(first + 2));
  EXPECT_EQ(once.actions, all.actions.leftCols(first + 1));
  // a drive that never sticks is stored whole
  EXPECT_EQ(f.driveFrom(f.pose(1.5f, 3.5f, 0.f), f.at(10.5f, 3.5f), "gcp2", 10, true).length(), 10);
}

TEST(TwoGoalHer, AbsorbingWeightSamplesTheCrashStepThatManyTimesAsOften) {
  Fixture f;
  const Episode crash = f.driveFrom(f.pose(9.5f, 3.5f, 0.f), f.at(3.5f, 5.2f), "gcp2", 20, true);
  const Episode clear = f.driveFrom(f.pose(1.5f, 3.5f, 0.f), f.at(10.5f, 3.5f), "gcp2", 10, true);
  ASSERT_TRUE(crash.absorbingAfter(crash.length() - 1));
  ASSERT_TRUE(clear.absorbing.empty());
  InputBuilder inputs(f.env, true);
  for (const bool episode_first : {false, true})
    for (const int k : {1, 5}) {
      HerConfig her = HerConfig::parse("both", 0.8f);
      her.absorbing_terminal = her.absorbing_once = true;
      her.absorbing_weight = k;
      her.episode_first = episode_first;
      EpisodeBuffer buf(1000, f.env, f.counting, AgentSpec::parse("gcp2"), her);
      buf.add(crash);
      buf.add(clear);
      EXPECT_EQ(buf.transitions(), crash.length() + clear.length());  // the weight changes sampling, not what is stored
      Rng rng(5);
      const BatchDraws d = buf.drawBatch(20000, rng);
      std::vector<int> count(static_cast<std::size_t>(crash.length() + clear.length()), 0);
      for (std::size_t i = 0; i < d.step.size(); ++i)
        ++count[static_cast<std::size_t>(d.episode[i] * crash.length() + d.step[i])];
      // uniform over slots: one per step, k for the crash; episode first: half the draws each, then over its slots
      const double slots = crash.length() + clear.length() + (k - 1);
      for (std::size_t j = 0; j < count.size(); ++j) {
        const bool in_crash = static_cast<int>(j) < crash.length(), crash_step = static_cast<int>(j) == crash.length() - 1;
        const double per_slot = episode_first ? 10000.0 / (in_crash ? crash.length() + k - 1 : clear.length()) : 20000 / slots;
        const double want = (crash_step ? k : 1) * per_slot;
        EXPECT_NEAR(count[j], want, 5 * std::sqrt(want)) << "k " << k << " episode_first " << episode_first << " slot " << j;
      }
    }
}

TEST(TwoGoalHer, ClipFinalCapsTheTargetWhereBgIsFgAndClipAllEverywhere) {
  Fixture f;
  HerConfig her = HerConfig::parse("both", 0.8f);
  her.clip_final = true;
  EpisodeBuffer buf(1000, f.env, f.counting, AgentSpec::parse("gcp2"), her);
  buf.add(f.drive("gcp2", 20));
  InputBuilder inputs(f.env, true);
  Rng rng(9);
  SampledGoals g;
  const SacBatch b = buf.sample(512, inputs, rng, &g);
  ASSERT_EQ(b.target_max.size(), 512);
  int capped = 0;
  for (int i = 0; i < 512; ++i) {
    const bool same = g.bg.col(i) == g.fg.col(i);
    EXPECT_EQ(b.target_max[i], same ? 1.f : std::numeric_limits<float>::infinity()) << i;
    capped += same;
  }
  EXPECT_GT(capped, 0);
  EXPECT_LT(capped, 512);
  her.clip_final = false;
  her.clip_all = true;  // every target: 2 where bg != fg
  EpisodeBuffer all(1000, f.env, f.counting, AgentSpec::parse("gcp2"), her);
  all.add(f.drive("gcp2", 20));
  const SacBatch ba = all.sample(512, inputs, rng, &g);
  for (int i = 0; i < 512; ++i) EXPECT_EQ(ba.target_max[i], g.bg.col(i) == g.fg.col(i) ? 1.f : 2.f) << i;
  her.clip_all = false;
  EpisodeBuffer plain(1000, f.env, f.counting, AgentSpec::parse("gcp2"), her);
  plain.add(f.drive("gcp2", 20));
  EXPECT_EQ(plain.sample(8, inputs, rng).target_max.size(), 0);  // off by default: the paper's targets
}

namespace {
/// An episode of T steps whose every float says where it is: value = 1000 * id + position.
Episode numbered(int id, int T, int substeps, bool absorbing) {
  Episode e;
  e.obs.resize(4, T + 1);
  e.ag.resize(2, T + 1);
  e.actions.resize(1, T);
  e.paths.resize(2, T * substeps);
  e.bg.resize(2, T);
  e.fg.resize(2, T);
  float v = 1000.f * static_cast<float>(id);
  for (Matrix* m : {&e.obs, &e.ag, &e.actions, &e.paths, &e.bg, &e.fg})
    for (Eigen::Index k = 0; k < m->size(); ++k) m->data()[k] = v++;
  e.env_goal = Vector::Constant(2, v);
  if (absorbing)
    for (int t = 0; t < T; ++t) e.absorbing.push_back(static_cast<unsigned char>(t % 3 == 0));
  e.substeps = substeps;
  e.env_terminal = id % 2 == 0;
  return e;
}

void expectSame(const EpisodeView& v, const Episode& e) {
  EXPECT_EQ(v.obs, e.obs);
  EXPECT_EQ(v.ag, e.ag);
  EXPECT_EQ(v.actions, e.actions);
  EXPECT_EQ(v.paths, e.paths);
  EXPECT_EQ(v.bg, e.bg);
  EXPECT_EQ(v.fg, e.fg);
  EXPECT_EQ(v.env_goal, e.env_goal);
  EXPECT_EQ(v.substeps, e.substeps);
  EXPECT_EQ(v.env_terminal, e.env_terminal);
  for (int t = 0; t < e.length(); ++t) EXPECT_EQ(v.absorbingAfter(t), e.absorbingAfter(t));
}
}  // namespace

// Episodes of many lengths through a store that keeps about 2000 steps: what it returns is what went in, across the
// moves to the front and the growth, and the block stays within a few percent of the floats it holds.
TEST(EpisodeStoreTest, ReturnsWhatWasStoredAndStaysNearItsSize) {
  EpisodeStore store;
  std::deque<Episode> kept;
  long steps = 0;
  std::size_t most_used = 0;
  for (int id = 0; id < 3000; ++id) {
    const int T = 1 + (id * 37) % 120, substeps = 1 + id % 3;
    kept.push_back(numbered(id, T, substeps, id % 5 == 0));
    store.push(kept.back());
    steps += T;
    while (steps > 2000) {
      steps -= kept.front().length();
      kept.pop_front();
      store.popFront();
    }
    most_used = std::max(most_used, store.usedFloats());
    if (id % 500 == 0 || id > 2990) {
      ASSERT_EQ(store.size(), kept.size());
      for (std::size_t i = 0; i < kept.size(); ++i) expectSame(store[i], kept[i]);
    }
  }
  EXPECT_LE(store.allocatedFloats(), most_used + most_used / 40 + 1024 + 2000);
  const Episode copied = store[3].copy();
  expectSame(store[3], copied);
}

// The oldest dropped, then an episode larger than all the room left: the stored ones move to the front before the
// block grows, so the new one lands inside it.
TEST(EpisodeStoreTest, GrowsAfterDroppingTheOldest) {
  EpisodeStore store;
  std::deque<Episode> kept;
  for (int id = 0; id < 20; ++id) {
    kept.push_back(numbered(id, 10, 1, false));
    store.push(kept.back());
  }
  for (int i = 0; i < 15; ++i) {
    kept.pop_front();
    store.popFront();
  }
  kept.push_back(numbered(99, 400, 2, true));
  store.push(kept.back());
  ASSERT_EQ(store.size(), kept.size());
  for (std::size_t i = 0; i < kept.size(); ++i) expectSame(store[i], kept[i]);
  EXPECT_LE(store.usedFloats(), store.allocatedFloats());
}
