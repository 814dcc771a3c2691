#pragma once
#include <deque>
#include <string>
#include <utility>
#include <vector>

#include "gcp_core/agent/agent_spec.h"
#include "gcp_core/agent/xgc.h"
#include "gcp_core/env/env.h"
#include "gcp_core/planner/planner.h"
#include "gcp_core/sac/sac.h"

namespace gcp::core {

/// One whole episode: states s_0..s_T, and for each step t < T the action, the sub-step path of phi,
/// the stored goals (bg_t, fg_t as conditioned while acting) and the environment's own end flags.
struct Episode {
  Matrix obs;      ///< obs_dim x (T + 1)
  Matrix ag;       ///< goal_dim x (T + 1): phi(s_k)
  Matrix actions;  ///< action_dim x T
  Matrix paths;    ///< goal_dim x (T * substeps)
  Matrix bg, fg;   ///< goal_dim x T
  std::vector<unsigned char> absorbing;  ///< T flags: s_{t+1} absorbing (StepResult::absorbing); empty: none is
  Vector env_goal;
  int substeps = 1;
  bool env_terminal = false;  ///< ended by the environment (not a time-out)
  int length() const { return static_cast<int>(actions.cols()); }
  auto path(int t) const { return paths.middleCols(static_cast<Eigen::Index>(t) * substeps, substeps); }
  bool absorbingAfter(int t) const { return !absorbing.empty() && absorbing[static_cast<std::size_t>(t)] != 0; }
};

/// A stored episode read in place from the buffer's storage, with Episode's fields; valid until the buffer next
/// changes (add, load).
struct EpisodeView {
  using Cols = Eigen::Map<const Matrix>;
  Cols obs, ag, actions, paths, bg, fg;
  Eigen::Map<const Vector> env_goal;
  const unsigned char* absorbing = nullptr;  ///< T flags, or nullptr where none is set
  int substeps = 1;
  bool env_terminal = false;
  int length() const { return static_cast<int>(actions.cols()); }
  auto path(int t) const { return paths.middleCols(static_cast<Eigen::Index>(t) * substeps, substeps); }
  bool absorbingAfter(int t) const { return absorbing != nullptr && absorbing[t] != 0; }
  /// A copy that owns its matrices.
  Episode copy() const;
};

/// Episodes back to back in one block of floats, oldest first: each episode's matrices and nothing else, plus a
/// 16-byte record. Dropping the oldest frees its floats at the front; when the newest does not fit at the end the
/// stored ones move to the front, and the block grows (to a fortieth beyond what it must hold) only when they fill it.
/// So the memory stays within a few percent of the floats stored, and does not grow once the buffer is full; a full
/// buffer moves its floats once per fortieth of its capacity added.
class EpisodeStore {
 public:
  EpisodeStore() = default;
  EpisodeStore(const EpisodeStore&) = delete;
  EpisodeStore& operator=(const EpisodeStore&) = delete;
  ~EpisodeStore();
  void push(const Episode& e);
  void popFront();
  void clear();
  std::size_t size() const { return records_.size(); }
  int length(std::size_t i) const { return records_[i].length; }
  EpisodeView operator[](std::size_t i) const;
  /// Floats allocated for the block (its capacity), and floats the stored episodes use.
  std::size_t allocatedFloats() const { return size_; }
  std::size_t usedFloats() const { return tail_ - head_; }

 private:
  struct Record {
    std::size_t at;  ///< first float of the episode in the block
    std::int32_t length;
    std::int16_t substeps;
    bool terminal, absorbing;
  };
  std::size_t floatsOf(const Record& r) const;
  /// Room for n more floats at the end: move the stored episodes to the front, or grow.
  void makeRoom(std::size_t n);

  float* data_ = nullptr;
  std::size_t size_ = 0, head_ = 0, tail_ = 0;
  Eigen::Index obs_ = 0, goal_ = 0, action_ = 0;  ///< sizes of every stored episode (set by the first)
  std::deque<Record> records_;
};

/// Builds an episode step by step.
class EpisodeWriter {
 public:
  /// absorbing_once: steps after an absorbing one are not stored (HerConfig::absorbing_once).
  explicit EpisodeWriter(bool absorbing_once = false) : absorbing_once_(absorbing_once) {}
  void begin(const Vector& obs, const Vector& ag, const Vector& env_goal);
  /// Store the step; false where it repeats an absorbing step and is left out (absorbing_once).
  bool add(const Vector& action, const Vector& bg, const Vector& fg, const StepResult& step, const Vector& next_ag);
  Episode finish();
  int length() const { return static_cast<int>(actions_.size()); }

 private:
  std::vector<Vector> obs_, ag_, actions_, bg_, fg_;
  std::vector<Matrix> paths_;
  std::vector<unsigned char> absorbing_;
  Vector env_goal_;
  bool terminal_ = false;
  bool absorbing_once_ = false;
};

/// What a sampled batch holds besides the network inputs, for tests and logs.
struct SampledGoals {
  Matrix bg, fg, next_bg;  ///< goal_dim x B, as used in the target
  std::vector<int> episode, step;
  std::vector<int> next_step;  ///< the state the target bootstraps from: step + 1, or further with n_step
  std::vector<bool> relabelled;
  int planner_queries = 0;  ///< transitions whose bg' was recomputed with the planner (bg reached, fg not)
  /// Of those, the ones whose bg' lies behind the agent (goalBehind(bg' - ag', ag' - ag)). A car that cannot turn
  /// round cannot reach such a goal; the planner joined only at nodes gave many.
  int behind = 0;
  /// Samples dropped because the planner refused their bg' (PlanRefused), with its message; the batch is smaller by
  /// as many.
  std::vector<std::string> refusals;
};

/// The random part of a batch: which stored transitions, with their goals after relabelling. Drawing it is all
/// of a batch's use of the random stream; completing it (rewards, the planner's bg', network inputs) uses none,
/// so it can be done on another thread, overlapped with the update before it (Trainer::learn).
struct BatchDraws {
  std::vector<int> episode, step;
  std::vector<bool> relabelled;
  Matrix bg, fg;  ///< goal_dim x B
};

/// Whether her.clip_final / her.clip_all can bind: two-goal agents' targets in goal-terminal environments only (a
/// goal reached ends the episode, so what the goals can pay bounds the return). Trainer warns where they cannot.
bool targetClipsApply(const AgentSpec& spec, const Env& env);

/// Replay of whole episodes with relabelling at sample time: two-goal HER on the xGC-MDP for GCP agents,
/// single-goal HER on the standard GC-MDP otherwise. Rewards and terminals are always recomputed.
class EpisodeBuffer {
 public:
  EpisodeBuffer(long capacity, const Env& env, const Planner& planner, const AgentSpec& spec, const HerConfig& her);

  void add(Episode ep);
  long transitions() const { return ever_ - dropped_; }
  std::size_t episodes() const { return episodes_.size(); }
  /// Episode i (0: the oldest stored), read in place.
  EpisodeView episode(std::size_t i) const { return episodes_[i]; }
  /// The storage, for memory figures.
  const EpisodeStore& store() const { return episodes_; }

  /// Every stored episode into a state file; load replaces the contents with them, checking each episode's shapes
  /// against the environment's sizes (what a resumed run samples from is what the interrupted one held).
  void save(StateWriter& w) const;
  void load(StateReader& r);

  /// Sample B transitions uniformly; relabel, recompute r / term / bg' (one batched planner call):
  /// complete(drawBatch(batch_size, rng), ...).
  SacBatch sample(int batch_size, const InputBuilder& inputs, Rng& rng, SampledGoals* goals = nullptr) const;
  /// The draws of a batch of B samples (transitions, relabelling), as sample() makes them.
  BatchDraws drawBatch(int batch_size, Rng& rng) const;
  /// The batch of `draws`: targets, bg' (the planner's calls), inputs. Reads the buffer and calls the planner;
  /// changes nothing, and draws nothing.
  SacBatch complete(const BatchDraws& draws, const InputBuilder& inputs, SampledGoals* goals = nullptr) const;

 private:
  /// The TD target of one sampled transition: the (n-step) reward sum, its discount, whether it ends, the state and
  /// bg it bootstraps from, and whether that bg' still needs the planner (bg reached on the last step).
  struct Target {
    float ret = 0.f, discount = 1.f;
    bool terminal = false, replan = false;
    Vector next_bg;
    int next_step = 0;
    std::string refused;  ///< the planner's refusal of a bg' inside the n steps (the sample is dropped)
  };
  /// A stored transition (episode, step): uniformly over transitions, or an episode first (her.sampling).
  std::pair<std::size_t, int> draw(Rng& rng) const;
  Target target(const EpisodeView& ep, int t, const Vector& bg, const Vector& fg) const;
  /// bg' of the transitions `which` from one batched planner call; where the batch is refused, query by query, and
  /// the refused ones are added to `dropped`.
  void replan(const std::vector<Eigen::Index>& which, SampledGoals& sg, std::vector<Eigen::Index>& dropped) const;

  long capacity_;
  const Env& env_;
  const Planner& planner_;
  AgentSpec spec_;
  HerConfig her_;
  EpisodeStore episodes_;
  /// Sampling slots of an episode of `length` stored steps: one per step, absorbing_weight for a last step that is
  /// absorbing (a crash stored once).
  long slotsOf(int length, bool absorbing_last) const;
  /// cumulative_[i]: sampling slots ever stored up to the end of stored episode i (dropped ones included), so
  /// dropping the oldest episode pops one entry; a slot is a transition unless her.absorbing_weight > 1.
  std::deque<long> cumulative_;
  long ever_ = 0, dropped_ = 0;  ///< transitions ever stored; of those, dropped with the oldest episodes
  long slots_ever_ = 0, slots_dropped_ = 0;  ///< the same in sampling slots
};

}  // namespace gcp::core
