#include "gcp_core/replay/episode_buffer.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <new>
#include <stdexcept>

namespace gcp::core {

bool targetClipsApply(const AgentSpec& spec, const Env& env) { return spec.twoGoals() && env.goalsTerminal(); }
namespace {
Matrix stack(const std::vector<Vector>& cols, Eigen::Index rows) {
  Matrix m(rows, static_cast<Eigen::Index>(cols.size()));
  for (std::size_t i = 0; i < cols.size(); ++i) m.col(static_cast<Eigen::Index>(i)) = cols[i];
  return m;
}
}  // namespace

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

bool EpisodeWriter::add(const Vector& action, const Vector& bg, const Vector& fg, const StepResult& step, const Vector& next_ag) {
  if (absorbing_once_ && !absorbing_.empty() && absorbing_.back() != 0) return false;
  actions_.push_back(action);
  bg_.push_back(bg);
  fg_.push_back(fg);
  paths_.push_back(step.achieved_path);
  absorbing_.push_back(step.absorbing ? 1 : 0);
  obs_.push_back(step.obs);
  ag_.push_back(next_ag);
  terminal_ = step.terminal;
  return true;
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

Episode EpisodeView::copy() const {
  Episode e;
  e.obs = obs;
  e.ag = ag;
  e.actions = actions;
  e.paths = paths;
  e.bg = bg;
  e.fg = fg;
  if (absorbing != nullptr) e.absorbing.assign(absorbing, absorbing + length());
  e.env_goal = env_goal;
  e.substeps = substeps;
  e.env_terminal = env_terminal;
  return e;
}

EpisodeStore::~EpisodeStore() { std::free(data_); }

std::size_t EpisodeStore::floatsOf(const Record& r) const {
  const auto T = static_cast<std::size_t>(r.length), o = static_cast<std::size_t>(obs_), g = static_cast<std::size_t>(goal_);
  return (o + g) * (T + 1) + static_cast<std::size_t>(action_) * T + g * T * static_cast<std::size_t>(r.substeps) + 2 * g * T + g +
         (r.absorbing ? (T + 3) / 4 : 0);
}

void EpisodeStore::makeRoom(std::size_t n) {
  const std::size_t used = tail_ - head_;
  if (head_ > 0) {  // move the stored episodes to the front (before any growth: the block then holds used + n)
    std::memmove(data_, data_ + head_, used * sizeof(float));
    for (Record& r : records_) r.at -= head_;
    head_ = 0;
    tail_ = used;
    if (tail_ + n <= size_) return;
  }
  const std::size_t grown = (used + n) + (used + n) / 40 + 1024;
  auto* p = static_cast<float*>(std::realloc(data_, grown * sizeof(float)));  // large blocks: mremap, no copy
  if (p == nullptr) throw std::bad_alloc();
  data_ = p;
  size_ = grown;
}

void EpisodeStore::push(const Episode& e) {
  if (records_.empty() && size_ == 0) {
    obs_ = e.obs.rows();
    goal_ = e.ag.rows();
    action_ = e.actions.rows();
  }
  if (e.obs.rows() != obs_ || e.ag.rows() != goal_ || e.actions.rows() != action_)
    throw std::logic_error("EpisodeStore::push: an episode of other sizes than the stored ones");
  Record r{0, e.length(), static_cast<std::int16_t>(e.substeps), e.env_terminal, !e.absorbing.empty()};
  const std::size_t n = floatsOf(r);
  if (tail_ + n > size_) makeRoom(n);
  if (tail_ + n > size_) throw std::logic_error("EpisodeStore::push: no room after makeRoom");
  r.at = tail_;
  float* p = data_ + tail_;
  for (const Matrix* m : {&e.obs, &e.ag, &e.actions, &e.paths, &e.bg, &e.fg}) p = std::copy_n(m->data(), m->size(), p);
  p = std::copy_n(e.env_goal.data(), goal_, p);
  if (r.absorbing) std::memcpy(p, e.absorbing.data(), e.absorbing.size());
  tail_ += n;
  records_.push_back(r);
}

void EpisodeStore::popFront() {
  records_.pop_front();
  if (records_.empty()) head_ = tail_ = 0;
  else head_ = records_.front().at;
}

void EpisodeStore::clear() {
  records_.clear();
  head_ = tail_ = 0;
}

EpisodeView EpisodeStore::operator[](std::size_t i) const {
  const Record& r = records_[i];
  const Eigen::Index T = r.length, s = r.substeps;
  const float* p = data_ + r.at;
  auto take = [&p](Eigen::Index rows, Eigen::Index cols) {
    EpisodeView::Cols m(p, rows, cols);
    p += rows * cols;
    return m;
  };
  auto obs = take(obs_, T + 1), ag = take(goal_, T + 1), actions = take(action_, T), paths = take(goal_, T * s), bg = take(goal_, T),
       fg = take(goal_, T);
  const Eigen::Map<const Vector> goal(p, goal_);
  p += goal_;
  return {obs, ag, actions, paths, bg, fg, goal, r.absorbing ? reinterpret_cast<const unsigned char*>(p) : nullptr, r.substeps, r.terminal};
}

EpisodeBuffer::EpisodeBuffer(long capacity, const Env& env, const Planner& planner, const AgentSpec& spec, const HerConfig& her)
    : capacity_(capacity), env_(env), planner_(planner), spec_(spec), her_(her) {}

long EpisodeBuffer::slotsOf(int length, bool absorbing_last) const {
  return length + (absorbing_last ? her_.absorbing_weight - 1 : 0);
}

void EpisodeBuffer::add(Episode ep) {
  const long slots = slotsOf(ep.length(), ep.absorbingAfter(ep.length() - 1));
  episodes_.push(ep);
  ever_ += ep.length();
  slots_ever_ += slots;
  cumulative_.push_back(slots_ever_);
  while (transitions() > capacity_ && episodes_.size() > 1) {
    dropped_ += episodes_.length(0);
    slots_dropped_ = cumulative_.front();
    episodes_.popFront();
    cumulative_.pop_front();
  }
}

void EpisodeBuffer::save(StateWriter& w) const {
  w.pod(static_cast<std::int64_t>(episodes_.size()));
  for (std::size_t i = 0; i < episodes_.size(); ++i) {
    const EpisodeView e = episodes_[i];
    for (const EpisodeView::Cols* m : {&e.obs, &e.ag, &e.actions, &e.paths, &e.bg, &e.fg}) w.matrix(*m);
    const std::size_t flags = e.absorbing != nullptr ? static_cast<std::size_t>(e.length()) : 0;
    w.pod(static_cast<std::int64_t>(flags));
    w.bytes(e.absorbing, flags);
    w.vector(e.env_goal);
    w.pod(static_cast<std::int32_t>(e.substeps));
    w.pod(static_cast<std::uint8_t>(e.env_terminal));
  }
}

void EpisodeBuffer::load(StateReader& r) {
  episodes_.clear();
  cumulative_.clear();
  ever_ = dropped_ = slots_ever_ = slots_dropped_ = 0;
  const auto n = r.count("replay episode count", static_cast<std::int64_t>(r.left()));
  const auto o = env_.obsDim(), g = env_.goalDim(), a = env_.actionDim();
  for (std::int64_t i = 0; i < n; ++i) {
    const std::string what = "replay episode " + std::to_string(i);
    Episode e;
    for (Matrix* m : {&e.obs, &e.ag, &e.actions, &e.paths, &e.bg, &e.fg}) *m = r.matrix(what);
    e.absorbing.resize(static_cast<std::size_t>(r.count(what + " absorbing flags", e.actions.cols())));
    r.bytes(e.absorbing.data(), e.absorbing.size(), what);
    const Matrix goal = r.matrix(what + " goal");
    if (goal.cols() != 1 || goal.rows() != g) r.fail(what + " goal is not a column of " + std::to_string(g) + ": corrupt");
    e.env_goal = goal.col(0);
    e.substeps = r.pod<std::int32_t>(what);
    e.env_terminal = r.pod<std::uint8_t>(what) != 0;
    const auto T = e.actions.cols();
    const bool ok = T >= 1 && e.obs.rows() == o && e.obs.cols() == T + 1 && e.ag.rows() == g && e.ag.cols() == T + 1 &&
                    e.actions.rows() == a && e.substeps >= 1 && e.paths.rows() == g && e.paths.cols() == T * e.substeps &&
                    e.bg.rows() == g && e.bg.cols() == T && e.fg.rows() == g && e.fg.cols() == T &&
                    (e.absorbing.empty() || static_cast<Eigen::Index>(e.absorbing.size()) == T);
    if (!ok) r.fail(what + " has shapes that do not fit " + env_.name() + " (obs " + std::to_string(o) + ", goal " + std::to_string(g) +
                    ", action " + std::to_string(a) + "): corrupt, or a checkpoint of another environment");
    add(std::move(e));
  }
}

std::pair<std::size_t, int> EpisodeBuffer::draw(Rng& rng) const {
  if (her_.episode_first) {  // the paper's Alg. 2: an episode, then a step of it
    const auto e = static_cast<std::size_t>(rng.uniformInt(0, static_cast<long>(episodes_.size()) - 1));
    const int T = episodes_.length(e);
    const long slots = slotsOf(T, episodes_[e].absorbingAfter(T - 1));  // T, and absorbing_weight - 1 more for a crash
    return {e, static_cast<int>(std::min<long>(rng.uniformInt(0, slots - 1), T - 1))};
  }
  // each stored step one slot, a crash's step absorbing_weight slots (the episode's last: absorbing_once)
  const long flat = static_cast<long>(rng.uniformInt(0, slots_ever_ - slots_dropped_ - 1));
  const long at = flat + slots_dropped_;  // counted from the first slot ever stored
  const auto e = static_cast<std::size_t>(std::upper_bound(cumulative_.begin(), cumulative_.end(), at) - cumulative_.begin());
  const long t = at - (e == 0 ? slots_dropped_ : cumulative_[e - 1]);
  return {e, static_cast<int>(std::min<long>(t, episodes_.length(e) - 1))};
}

EpisodeBuffer::Target EpisodeBuffer::target(const EpisodeView& ep, int t, const Vector& bg, const Vector& fg) const {
  // rewards of the (relabelled) goals from step t on: one step, or up to n_step with eq. 5's switches between
  Target r;
  r.next_bg = bg;  // eq. 5, "otherwise" branch; the goal-fixed GC-MDP always keeps it
  const bool two = spec_.twoGoals();
  int k = t;
  for (int m = 1;; ++m, ++k) {
    const auto path = ep.path(k);
    const auto next_obs = ep.obs.col(k + 1);
    r.ret += r.discount * xgcReward(env_, path, next_obs, r.next_bg);
    r.discount *= her_.gamma;
    // an absorbing s_{k+1} earns nothing after this step, under any goal: the target is the rewards alone
    r.terminal = xgcTerminal(env_, path, next_obs, fg) || (her_.absorbing_terminal && ep.absorbingAfter(k));
    const bool switched = two && !r.terminal && env_.reached(path, r.next_bg);
    if (r.terminal || m >= her_.n_step || k + 1 == ep.length()) {
      r.replan = switched;  // its bg' comes from the batched planner call of sample()
      break;
    }
    if (!switched) continue;
    try {
      r.next_bg = planner_.firstGoals(ep.ag.col(k + 1), fg).col(0);
    } catch (const PlanRefused& e) {
      r.refused = e.what();
      break;
    }
  }
  r.next_step = k + 1;
  return r;
}

namespace {
std::string pointText(const Eigen::Ref<const Vector>& p) {
  std::string s = "(";
  for (Eigen::Index i = 0; i < p.size(); ++i) s += (i ? ", " : "") + std::to_string(p[i]);
  return s + ")";
}

/// Keep the columns (entries) `keep` of m.
template <class M>
void keepCols(M& m, const std::vector<Eigen::Index>& keep) {
  if (m.size() == 0) return;
  M out(m.rows(), static_cast<Eigen::Index>(keep.size()));
  for (std::size_t k = 0; k < keep.size(); ++k) out.col(static_cast<Eigen::Index>(k)) = m.col(keep[k]);
  m = std::move(out);
}
template <class T>
void keepItems(std::vector<T>& v, const std::vector<Eigen::Index>& keep) {
  std::vector<T> out;
  for (const Eigen::Index i : keep) out.push_back(v[static_cast<std::size_t>(i)]);
  v = std::move(out);
}

/// Drop the samples `dropped` (refused by the planner) from a batch being built.
void dropSamples(const std::vector<Eigen::Index>& dropped, SampledGoals& sg, SacBatch& b) {
  std::vector<Eigen::Index> keep;
  for (Eigen::Index i = 0; i < static_cast<Eigen::Index>(sg.episode.size()); ++i)
    if (std::find(dropped.begin(), dropped.end(), i) == dropped.end()) keep.push_back(i);
  for (Matrix* m : {&sg.bg, &sg.fg, &sg.next_bg, &b.action}) keepCols(*m, keep);
  for (Vector* v : {&b.reward, &b.terminal, &b.discount, &b.target_max}) keepCols(*v, keep);
  keepItems(sg.episode, keep);
  keepItems(sg.step, keep);
  keepItems(sg.next_step, keep);
  keepItems(sg.relabelled, keep);
}
}  // namespace

void EpisodeBuffer::replan(const std::vector<Eigen::Index>& which, SampledGoals& sg, std::vector<Eigen::Index>& dropped) const {
  if (which.empty()) return;
  // eq. 5: bg_{t+1} = plan(s_{t+1}, fg)[0], all queries of the batch in one call
  const Eigen::Index g = env_.goalDim();
  Matrix from(g, static_cast<Eigen::Index>(which.size())), finals(g, from.cols());
  for (std::size_t k = 0; k < which.size(); ++k) {
    from.col(static_cast<Eigen::Index>(k)) = episodes_[sg.episode[which[k]]].ag.col(sg.next_step[which[k]]);
    finals.col(static_cast<Eigen::Index>(k)) = sg.fg.col(which[k]);
  }
  Matrix first;
  std::vector<bool> refused(which.size(), false);
  try {
    first = planner_.firstGoals(from, finals);
  } catch (const PlanRefused&) {  // which queries: one by one (rare, so the cost does not matter)
    first.resize(g, from.cols());
    for (std::size_t k = 0; k < which.size(); ++k) {
      const PlanResult p = planner_.plan(from.col(static_cast<Eigen::Index>(k)), finals.col(static_cast<Eigen::Index>(k)));
      refused[k] = !p.ok;
      if (p.ok) first.col(static_cast<Eigen::Index>(k)) = p.goals.col(0);
      if (!p.ok) sg.refusals.push_back("HER's bg' from " + pointText(from.col(static_cast<Eigen::Index>(k))) + " to " +
                                       pointText(finals.col(static_cast<Eigen::Index>(k))) + ": " + p.message);
    }
  }
  for (std::size_t k = 0; k < which.size(); ++k) {
    const Eigen::Index i = which[k];
    if (refused[k]) {
      dropped.push_back(i);
      continue;
    }
    sg.next_bg.col(i) = first.col(static_cast<Eigen::Index>(k));
    const EpisodeView ep = episodes_[sg.episode[i]];
    const Vector motion = ep.ag.col(sg.next_step[i]) - ep.ag.col(sg.next_step[i] - 1);
    sg.behind += goalBehind(sg.next_bg.col(i) - ep.ag.col(sg.next_step[i]), motion);
  }
  sg.planner_queries = static_cast<int>(which.size());
}

SacBatch EpisodeBuffer::sample(int n, const InputBuilder& inputs, Rng& rng, SampledGoals* out) const {
  return complete(drawBatch(n, rng), inputs, out);
}

BatchDraws EpisodeBuffer::drawBatch(int n, Rng& rng) const {
  if (transitions() == 0) throw std::logic_error("sampling an empty replay buffer: collect episodes first (raise learning start)");
  BatchDraws d;
  d.episode.resize(n);
  d.step.resize(n);
  d.relabelled.resize(n);
  d.bg.resize(env_.goalDim(), n);
  d.fg.resize(env_.goalDim(), n);
  for (int i = 0; i < n; ++i) {
    const auto [e, t] = draw(rng);
    const EpisodeView ep = episodes_[e];
    Vector bg = ep.bg.col(t), fg = spec_.twoGoals() ? Vector(ep.fg.col(t)) : bg;
    d.relabelled[i] = spec_.relabel(ep.ag, t, her_, rng, bg, fg);
    d.episode[i] = static_cast<int>(e);
    d.step[i] = t;
    d.bg.col(i) = bg;
    d.fg.col(i) = fg;
  }
  return d;
}

SacBatch EpisodeBuffer::complete(const BatchDraws& d, const InputBuilder& inputs, SampledGoals* out) const {
  int n = static_cast<int>(d.episode.size());
  const Eigen::Index g = env_.goalDim();
  SampledGoals sg;
  sg.bg = d.bg;
  sg.fg = d.fg;
  sg.next_bg.resize(g, n);
  sg.episode = d.episode;
  sg.step = d.step;
  sg.next_step.resize(n);
  sg.relabelled = d.relabelled;
  SacBatch b;
  b.action.resize(env_.actionDim(), n);
  b.reward.resize(n);
  b.terminal.resize(n);
  if (her_.n_step > 1) b.discount.resize(n);
  const bool clip = (her_.clip_final || her_.clip_all) && targetClipsApply(spec_, env_);
  if (clip) b.target_max = Vector::Constant(n, std::numeric_limits<float>::infinity());
  std::vector<Eigen::Index> need_plan, dropped;
  for (int i = 0; i < n; ++i) {
    const EpisodeView ep = episodes_[static_cast<std::size_t>(d.episode[i])];
    const int t = d.step[i];
    const Vector bg = d.bg.col(i), fg = d.fg.col(i);
    const Target r = target(ep, t, bg, fg);
    b.reward[i] = r.ret;
    b.terminal[i] = r.terminal ? 1.f : 0.f;
    if (her_.n_step > 1) b.discount[i] = r.discount;
    if (clip) b.target_max[i] = bg == fg ? 1.f : her_.clip_all ? 2.f : b.target_max[i];
    b.action.col(i) = ep.actions.col(t);
    sg.next_bg.col(i) = r.next_bg;
    sg.next_step[i] = r.next_step;
    if (r.replan) need_plan.push_back(i);
    if (!r.refused.empty()) dropped.push_back(i);
    if (!r.refused.empty()) sg.refusals.push_back("HER's bg' inside an n-step target: " + r.refused);
  }
  replan(need_plan, sg, dropped);
  if (!dropped.empty()) dropSamples(dropped, sg, b);
  n = static_cast<int>(sg.episode.size());
  b.input.resize(inputs.dim(), n);
  b.next_input.resize(inputs.dim(), n);
  for (int i = 0; i < n; ++i) {
    const EpisodeView ep = episodes_[sg.episode[i]];
    const int t = sg.step[i], s = sg.next_step[i];
    inputs.build(ep.obs.col(t), ep.ag.col(t), sg.bg.col(i), sg.fg.col(i), b.input.col(i));
    inputs.build(ep.obs.col(s), ep.ag.col(s), sg.next_bg.col(i), sg.fg.col(i), b.next_input.col(i));
  }
  if (out != nullptr) *out = std::move(sg);
  return b;
}

}  // namespace gcp::core
