#pragma once
#include <algorithm>
#include <string>

#include "gcp_core/util/rng.h"
#include "gcp_core/util/types.h"

namespace gcp::core {

/// Which goals two-goal HER relabels (the paper's ablations "w/o bg" and "w/o fg").
struct HerConfig {
  float relabel_prob = 0.8f;  ///< probability that a sampled transition is relabelled
  bool relabel_bg = true;     ///< replace bg_t by phi(s_k1)
  bool relabel_fg = true;     ///< replace fg by phi(s_k2)
  /// How the buffer draws a transition: uniformly over all stored transitions (false), or an episode uniformly and
  /// then a step of it (true, the paper's Alg. 2: short episodes, often the successful ones, weigh more).
  bool episode_first = false;
  /// Clip the TD target to 1 where bg = fg in goal-terminal environments: reaching that goal ends the episode
  /// with reward 1, the largest return there (HER clips its targets to the returns possible, Andrychowicz et al.
  /// 2017). Near pairs bg != fg are worth about 2, and an unclipped critic carries that over to bg = fg.
  bool clip_final = false;
  /// Clip every TD target to the most its goals can pay in goal-terminal environments: 2 where bg != fg (one for bg,
  /// one for fg, which ends the xGC-MDP), 1 where bg = fg; HER's clipping to the returns possible. The probes of
  /// issue 10 found SnakeMaze5's critic at about 2.4 where the ball stalls. Config key `her.clip_all`.
  bool clip_all = false;
  /// End the TD target at absorbing states (StepResult::absorbing: a Dubins car stuck on a wall until the episode
  /// ends). Their value is 0 under any policy, the same as a terminal state's; bootstrapped, it is only learnt
  /// through Q(s) <- gamma Q(s) and pulled up by the free states next to it. Not in the paper, whose Dubins
  /// Hallway is terminal only at the goal (the environment's episode still is). Config key `absorbing_terminal`.
  bool absorbing_terminal = false;
  /// Store an absorbing step once: the steps after it repeat it (a stuck car stays where it is until its episode
  /// ends) and are not stored, so a crash weighs one transition in the replay and in HER's future goals instead of
  /// the thirty-odd its episode repeats it. Needs absorbing_terminal (nothing stored bootstraps from the stuck
  /// state then). The environment's episode is unchanged. Ours, not in the paper. Config key `absorbing_once`.
  bool absorbing_once = false;
  /// Sample each stored absorbing step (a crash: the step onto a wall, stored once) this many times as often as any
  /// other stored step (of its episode, under her.sampling: episodes): a fixed priority on the transitions that say
  /// where the walls are, in the spirit of prioritized replay (Schaul et al. 2016) without its TD-error priorities
  /// or importance weights. 1: uniform. Needs absorbing_once. Ours, not in the paper; 4 on Dubins did not hold its
  /// seeds (issue 10, section 14). Config key `absorbing_weight`.
  int absorbing_weight = 1;
  /// Returns over up to n_step stored steps (1: the paper's one-step targets): the rewards r_t .. r_{t+m-1} of the
  /// relabelled goals, with eq. 5's goal switches inside the window, discounted, then gamma^m V(s_{t+m}). The
  /// window stops at a learning terminal and at the episode's end. The steps were taken by an older policy
  /// (the usual bias of off-policy n-step returns, as in Rainbow or D4PG). Config key `n_step`.
  int n_step = 1;
  float gamma = 0.99f;  ///< the discount of those sums: SAC's gamma (set from the run's sac.gamma)
  /// "both", "bg_only", "fg_only" or "none".
  static HerConfig parse(const std::string& mode, float prob);
  std::string mode() const;
  /// "transitions" or "episodes" (episode_first).
  std::string sampling() const { return episode_first ? "episodes" : "transitions"; }
};

/// Which agent, and its rules in one place: the goals it is conditioned on while acting (fgIndex), how HER
/// relabels its transitions (relabel) and which MDP its loss optimises (twoGoals: the xGC-MDP).
struct AgentSpec {
  enum class Kind {
    SacHer,     ///< conditioned on the environment's final goal; standard GC-MDP
    SacHerSeq,  ///< myopic: conditioned on bg = plan[0]; standard GC-MDP with the goal fixed per transition
    Gcp,        ///< GCP-N / GCP-final: conditioned on (bg, fg); xGC-MDP with two-goal HER
  };
  Kind kind = Kind::Gcp;
  int n = 2;  ///< GCP-N's N; 0 for GCP-final
  /// The paper's HER ablations (sec. 5.2): "_no_bg_her" (w/o bg) relabels only fg, "_no_fg_her" (w/o fg) only bg.
  bool her_bg = true, her_fg = true;
  std::string name = "gcp2";

  /// Two goals in the input (bg and fg) rather than one.
  bool twoGoals() const { return kind == Kind::Gcp; }
  /// The plan index of the second conditioning goal while acting on a plan of `plan_len` goals: min(N, len) - 1
  /// for GCP-N; -1 (the environment's final goal) for GCP-final and the one-goal agents.
  Eigen::Index fgIndex(Eigen::Index plan_len) const { return kind == Kind::Gcp && n > 0 ? std::min<Eigen::Index>(n, plan_len) - 1 : -1; }
  /// HER for a transition at step t of an episode with achieved goals `ag` (goal_dim x (T + 1)): with probability
  /// her.relabel_prob, GCP agents take the achieved goals of two future states s_k1, s_k2 (k uniform in [t + 1, T],
  /// the nearer one bg), the others one (bg = fg). `bg` and `fg` are replaced where relabelled; true if so.
  bool relabel(const Eigen::Ref<const Matrix>& ag, int t, const HerConfig& her, Rng& rng, Vector& bg, Vector& fg) const;
  /// Parse "sac_her", "sac_her_seq", "gcp_final", "gcp2", "gcp3", ..., a GCP name with "_no_bg_her" or "_no_fg_her"
  /// (gcp2_no_bg_her: the paper's GCP-2 w/o bg); throws UsageError listing the valid names.
  static AgentSpec parse(const std::string& name);
};

}  // namespace gcp::core
