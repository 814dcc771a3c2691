#include "gcp_core/replay/episode_buffer.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace gcp::core {
namespace {
Matrix stack(const std::vector<Vector>& cols, Eigen::Index rows) {
  Matrix m(rows, static_cast<Eigen::Index>(cols.size()));
  for (std::size_t i = 0; i < cols.size(); ++i) m.col(static_cast<Eigen::Index>(i)) = cols[i];
  return m;
}
}  // namespace

bool goalBehind(const Eigen::Ref<const Vector>& to_goal, const Eigen::Ref<const Vector>& motion) {
  const float n = to_goal.norm() * motion.norm();
  return n > 0 && to_goal.dot(motion) < -0.5f * n;
}

void EpisodeWriter::begin(const Vector& obs, const Vector& ag, const Vector& env_goal) {
  obs_ = {obs};
  ag_ = {ag};
  actions_.clear();
  bg_.clear();
  fg_.clear();
  paths_.clear();
  absorbing_.clear();
  env_goal_ = env_goal;
  terminal_ = false;
}

void EpisodeWriter::add(const Vector& action, const Vector& bg, const Vector& fg, const StepResult& step, const Vector& next_ag) {
  actions_.push_back(action);
  bg_.push_back(bg);
  fg_.push_back(fg);
  paths_.push_back(step.achieved_path);
  absorbing_.push_back(step.absorbing ? 1 : 0);
  obs_.push_back(step.obs);
  ag_.push_back(next_ag);
  terminal_ = step.terminal;
}

Episode EpisodeWriter::finish() {
  if (actions_.empty()) throw std::logic_error("EpisodeWriter::finish on an empty episode");
  Episode e;
  const Eigen::Index g = ag_[0].size();
  e.obs = stack(obs_, obs_[0].size());
  e.ag = stack(ag_, g);
  e.actions = stack(actions_, actions_[0].size());
  e.bg = stack(bg_, g);
  e.fg = stack(fg_, g);
  e.substeps = static_cast<int>(paths_[0].cols());
  e.paths.resize(g, static_cast<Eigen::Index>(paths_.size()) * e.substeps);
  for (std::size_t t = 0; t < paths_.size(); ++t) e.paths.middleCols(static_cast<Eigen::Index>(t) * e.substeps, e.substeps) = paths_[t];
  if (std::find(absorbing_.begin(), absorbing_.end(), 1) != absorbing_.end()) e.absorbing = absorbing_;
  e.env_goal = env_goal_;
  e.env_terminal = terminal_;
  return e;
}

EpisodeBuffer::EpisodeBuffer(long capacity, const Env& env, const Planner& planner, const AgentSpec& spec, const HerConfig& her)
    : capacity_(capacity), env_(env), planner_(planner), spec_(spec), her_(her) {}

void EpisodeBuffer::add(Episode ep) {
  transitions_ += ep.length();
  episodes_.push_back(std::move(ep));
  bool dropped = false;
  while (transitions_ > capacity_ && episodes_.size() > 1) {
    transitions_ -= episodes_.front().length();
    episodes_.pop_front();
    dropped = true;
  }
  if (dropped) {
    cumulative_.clear();
    long c = 0;
    for (const auto& e : episodes_) cumulative_.push_back(c += e.length());
  } else {
    cumulative_.push_back(transitions_);
  }
}

SacBatch EpisodeBuffer::sample(int n, const InputBuilder& inputs, Rng& rng, SampledGoals* out) const {
  if (transitions_ == 0) throw std::logic_error("sampling an empty replay buffer: collect episodes first (raise learning start)");
  const Eigen::Index g = env_.goalDim();
  SampledGoals sg;
  sg.bg.resize(g, n);
  sg.fg.resize(g, n);
  sg.next_bg.resize(g, n);
  sg.episode.resize(n);
  sg.step.resize(n);
  sg.relabelled.resize(n);
  SacBatch b;
  b.action.resize(env_.actionDim(), n);
  b.reward.resize(n);
  b.terminal.resize(n);
  if (her_.n_step > 1) b.discount.resize(n);
  sg.next_step.resize(n);
  const bool clip = her_.clip_final && spec_.twoGoals() && env_.goalsTerminal();
  if (clip) b.target_max = Vector::Constant(n, std::numeric_limits<float>::infinity());
  std::vector<Eigen::Index> need_plan;

  const bool two = spec_.twoGoals();
  for (int i = 0; i < n; ++i) {
    std::size_t e = 0;
    int t = 0;
    if (her_.episode_first) {  // the paper's Alg. 2: an episode, then a step of it
      e = static_cast<std::size_t>(rng.uniformInt(0, static_cast<long>(episodes_.size()) - 1));
      t = static_cast<int>(rng.uniformInt(0, episodes_[e].length() - 1));
    } else {
      const long flat = static_cast<long>(rng.uniformInt(0, transitions_ - 1));
      e = static_cast<std::size_t>(std::upper_bound(cumulative_.begin(), cumulative_.end(), flat) - cumulative_.begin());
      t = static_cast<int>(flat - (e == 0 ? 0 : cumulative_[e - 1]));
    }
    const Episode& ep = episodes_[e];
    const int tmax = ep.length();  // index of the last state
    Vector bg = ep.bg.col(t), fg = two ? Vector(ep.fg.col(t)) : bg;
    const bool relabel = spec_.relabel(ep.ag, t, her_, rng, bg, fg);
    // rewards of the (relabelled) goals from step t on: one step, or up to n_step with eq. 5's switches between
    Vector bgk = bg;  // eq. 5, "otherwise" branch; the goal-fixed GC-MDP always keeps it
    int k = t;
    float ret = 0.f, disc = 1.f;
    bool term = false, switch_last = false;
    for (int m = 1;; ++m, ++k) {
      const auto path = ep.path(k);
      const auto next_obs = ep.obs.col(k + 1);
      ret += disc * xgcReward(env_, path, next_obs, bgk);
      disc *= her_.gamma;
      // an absorbing s_{k+1} earns nothing after this step, under any goal: the target is the rewards alone
      term = xgcTerminal(env_, path, next_obs, fg) || (her_.absorbing_terminal && ep.absorbingAfter(k));
      const bool switched = two && !term && env_.reached(path, bgk);
      if (term || m >= her_.n_step || k + 1 == tmax) {
        switch_last = switched;  // its bg' comes from the batched planner call below
        break;
      }
      if (switched) bgk = planner_.firstGoals(ep.ag.col(k + 1), fg).col(0);
    }
    b.reward[i] = ret;
    b.terminal[i] = term ? 1.f : 0.f;
    if (her_.n_step > 1) b.discount[i] = disc;
    if (clip && bg == fg) b.target_max[i] = 1.f;
    sg.bg.col(i) = bg;
    sg.fg.col(i) = fg;
    sg.next_bg.col(i) = bgk;
    sg.next_step[i] = k + 1;
    if (switch_last) need_plan.push_back(i);
    b.action.col(i) = ep.actions.col(t);
    sg.episode[i] = static_cast<int>(e);
    sg.step[i] = t;
    sg.relabelled[i] = relabel;
  }

  if (!need_plan.empty()) {  // eq. 5: bg_{t+1} = plan(s_{t+1}, fg)[0], all queries of the batch in one call
    Matrix from(g, static_cast<Eigen::Index>(need_plan.size())), finals(g, from.cols());
    for (std::size_t k = 0; k < need_plan.size(); ++k) {
      const Eigen::Index i = need_plan[k];
      from.col(static_cast<Eigen::Index>(k)) = episodes_[sg.episode[i]].ag.col(sg.next_step[i]);
      finals.col(static_cast<Eigen::Index>(k)) = sg.fg.col(i);
    }
    const Matrix first = planner_.firstGoals(from, finals);
    for (std::size_t k = 0; k < need_plan.size(); ++k) {
      const Eigen::Index i = need_plan[k];
      sg.next_bg.col(i) = first.col(static_cast<Eigen::Index>(k));
      const Episode& ep = episodes_[sg.episode[i]];
      const Vector motion = ep.ag.col(sg.next_step[i]) - ep.ag.col(sg.next_step[i] - 1);
      sg.behind += goalBehind(sg.next_bg.col(i) - ep.ag.col(sg.next_step[i]), motion);
    }
    sg.planner_queries = static_cast<int>(need_plan.size());
  }

  b.input.resize(inputs.dim(), n);
  b.next_input.resize(inputs.dim(), n);
  for (int i = 0; i < n; ++i) {
    const Episode& ep = episodes_[sg.episode[i]];
    const int t = sg.step[i];
    inputs.build(ep.obs.col(t), ep.ag.col(t), sg.bg.col(i), sg.fg.col(i), b.input.col(i));
    const int s = sg.next_step[i];
    inputs.build(ep.obs.col(s), ep.ag.col(s), sg.next_bg.col(i), sg.fg.col(i), b.next_input.col(i));
  }
  if (out != nullptr) *out = std::move(sg);
  return b;
}

}  // namespace gcp::core
