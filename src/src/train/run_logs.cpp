#include "gcp_core/train/run_logs.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <ostream>
#include <sstream>

#include "gcp_core/train/run_folder.h"
#include "gcp_core/train/run_meta.h"

namespace gcp::core {
namespace fs = std::filesystem;
namespace {
std::string num(double v) {
  if (std::isnan(v)) return "nan";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

/// Values separated by spaces, to round-trip precision (one CSV field).
std::string floats(const Vector& v) {
  std::string s;
  char buf[32];
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    std::snprintf(buf, sizeof buf, i == 0 ? "%.9g" : " %.9g", static_cast<double>(v[i]));
    s += buf;
  }
  return s;
}

std::string duration(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  const long t = std::lround(s);
  std::ostringstream o;
  if (t >= 3600) o << t / 3600 << "h";
  if (t >= 60) o << std::setw(t >= 3600 ? 2 : 1) << std::setfill('0') << (t % 3600) / 60 << "m";
  o << std::setw(t >= 60 ? 2 : 1) << std::setfill('0') << t % 60 << "s";
  return o.str();
}

}  // namespace

void RunCsv::create(const fs::path& path, const std::string& header) {
  path_ = path;
  f_.open(path, std::ios::trunc);
  if (!f_) throw UsageError("cannot write " + path.string());
  f_ << header << "\n";
}

void RunCsv::resume(const fs::path& path, StateReader& r) {
  path_ = path;
  const auto size = r.pod<std::int64_t>(path.filename().string() + " size");
  std::error_code ec;
  const auto have = fs::file_size(path, ec);
  if (ec) r.fail("it continues " + path.string() + ", which cannot be read: " + ec.message());
  if (size < 0 || static_cast<std::uintmax_t>(size) > have)
    r.fail("it continues " + path.string() + " from byte " + std::to_string(size) + ", but the file holds " + std::to_string(have) +
           " bytes: was it replaced or cut?");
  fs::resize_file(path, static_cast<std::uintmax_t>(size));
  f_.open(path, std::ios::app);
  if (!f_) throw UsageError("cannot append to " + path.string());
}

void RunCsv::save(StateWriter& w) {
  f_.flush();
  if (!f_) throw UsageError("writing " + path_.string() + " failed (disk full?)");
  w.pod(static_cast<std::int64_t>(fs::file_size(path_)));
}

TrainCsv::TrainCsv(const fs::path& path, StateReader* resume) {
  if (resume != nullptr) {
    f_.resume(path, *resume);
    for (double* v : {&w_.ret, &w_.success, &w_.switches, &w_.len, &w_.critic, &w_.actor, &w_.alpha, &w_.entropy, &w_.q})
      *v = resume->pod<double>("train.csv window");
    for (long* v : {&w_.sampled, &w_.replanned, &w_.behind, &w_.refusals}) *v = resume->pod<std::int64_t>("train.csv window");
    w_.episodes = resume->pod<std::int32_t>("train.csv window");
    w_.updates = resume->pod<std::int32_t>("train.csv window");
    return;
  }
  // her_replanned: share of sampled transitions whose bg' the planner recomputed; her_bg_behind: share of those whose
  // bg' lies behind the agent's motion, more than 120 degrees from it (goalBehind: a goal a car must turn round
  // for); planner_refusals: queries the planner refused (HER samples dropped, training episodes ended or redrawn);
  // steps_per_s and wall_time (UTC) last: the wall clock's, which no two runs share
  f_.create(path, "step,episodes,episode_return,success,episode_length,goal_switches,critic_loss,actor_loss,alpha,entropy,q_mean,"
                 "her_replanned,her_bg_behind,planner_refusals,steps_per_s,wall_time");
}

void TrainCsv::save(StateWriter& w) {
  f_.save(w);
  for (double v : {w_.ret, w_.success, w_.switches, w_.len, w_.critic, w_.actor, w_.alpha, w_.entropy, w_.q}) w.pod(v);
  for (long v : {w_.sampled, w_.replanned, w_.behind, w_.refusals}) w.pod(static_cast<std::int64_t>(v));
  w.pod(static_cast<std::int32_t>(w_.episodes));
  w.pod(static_cast<std::int32_t>(w_.updates));
}

void TrainCsv::episode(double ret, bool success, int length, int switches) {
  w_.switches += switches;
  w_.len += length;
  w_.ret += ret;
  w_.success += success ? 1 : 0;
  ++w_.episodes;
}

void TrainCsv::update(const SacStats& st, const SampledGoals& sg, int batch) {
  w_.sampled += batch;
  w_.replanned += sg.planner_queries;
  w_.behind += sg.behind;
  w_.refusals += static_cast<long>(sg.refusals.size());
  w_.critic += st.critic_loss;
  w_.actor += st.actor_loss;
  w_.alpha += st.alpha;
  w_.entropy += st.entropy;
  w_.q += st.q_mean;
  ++w_.updates;
}

void TrainCsv::row(long step, double steps_per_s) {
  const double e = std::max(1, w_.episodes), u = std::max(1, w_.updates);
  f_.out() << step << "," << w_.episodes << "," << num(w_.ret / e) << "," << num(w_.success / e) << "," << num(w_.len / e) << ","
     << num(w_.switches / e) << "," << num(w_.critic / u) << "," << num(w_.actor / u) << "," << num(w_.alpha / u) << ","
     << num(w_.entropy / u) << "," << num(w_.q / u) << "," << num(static_cast<double>(w_.replanned) / std::max(1L, w_.sampled)) << ","
     << num(static_cast<double>(w_.behind) / std::max(1L, w_.replanned)) << "," << w_.refusals << "," << num(steps_per_s) << "," << utcNow() << "\n";
  f_.out().flush();
  w_ = Window{};
}

EvalLog::EvalLog(const fs::path& out, std::string env, std::string agent, StateReader* resume, bool keep)
    : ckpt_((out / "checkpoint.bin").string()),
      best_((out / "best.bin").string()),
      env_(std::move(env)),
      agent_(std::move(agent)),
      kept_(keep ? out / "checkpoints" : fs::path()) {
  if (keep) fs::create_directories(kept_);
  if (resume != nullptr) {
    f_.resume(out / "eval.csv", *resume);
    best_success_ = resume->pod<double>("best success");
    values_.resume(out / "value.csv", *resume);
    return;
  }
  // success_rate (and time to goal, return): the stochastic policy, eval_episodes per case (the paper's
  // protocol); deterministic_success_rate: tanh of the mean, once per case where the environment is deterministic;
  // wall_time: when the row was written (UTC)
  f_.create(out / "eval.csv", "step,success_rate,mean_time_to_goal,mean_return,episodes,deterministic_success_rate,wall_time");
  // one row per deterministic evaluation episode: the critic's min Q(s_0, bg_0, fg_0, a_0) and the episode's
  // discounted return of the agent's MDP until fg_0's terminal (EpisodeOutcome::value0, mc_return)
  values_.create(out / "value.csv", "step,case,episode,value_s0,mc_return");
}

void EvalLog::save(StateWriter& w) {
  f_.save(w);
  w.pod(best_success_);
  values_.save(w);
}

double EvalLog::record(long step, const EvalSummary& s, const EvalSummary& d, const Sac& sac) {
  f_.out() << step << "," << num(s.success_rate) << "," << num(s.mean_time_to_goal) << "," << num(s.mean_return) << "," << s.episodes << ","
     << num(d.success_rate) << "," << utcNow() << "\n";
  f_.out().flush();
  for (std::size_t i = 0; i < d.value0.size(); ++i) {
    const auto per_case = static_cast<std::size_t>(std::max(1, d.episodes_per_case));
    values_.out() << step << "," << i / per_case << "," << i % per_case << "," << num(d.value0[i]) << "," << num(d.mc_return[i]) << "\n";
  }
  values_.out().flush();
  const CheckpointInfo info{step, env_, agent_};
  saveCheckpoint(ckpt_, sac, info);
  if (!kept_.empty()) saveCheckpoint((kept_ / (std::to_string(step) + ".bin")).string(), sac, info);
  if (s.success_rate >= best_success_) {  // the latest on ties
    best_success_ = s.success_rate;
    saveCheckpoint(best_, sac, info);
  }
  return s.success_rate;
}

TransitionsCsv::TransitionsCsv(const fs::path& path, StateReader* resume) {
  if (resume != nullptr) {
    if (resume->pod<std::uint8_t>("transitions.csv flag") != 0) f_.resume(path, *resume);
    return;
  }
  if (!path.empty()) f_.create(path, "step,episode,t,obs,achieved_goal,bg,fg,action,reward,terminal,truncated,next_achieved_goal");
}

void TransitionsCsv::save(StateWriter& w) {
  w.pod(static_cast<std::uint8_t>(f_.isOpen()));
  if (f_.isOpen()) f_.save(w);
}

void TransitionsCsv::write(long step, long episode, int t, const Vector& obs, const Vector& ag, const Vector& bg, const Vector& fg,
                           const Vector& action, const StepResult& r, const Vector& next_ag) {
  if (!f_.isOpen()) return;
  f_.out() << step << "," << episode << "," << t << "," << floats(obs) << "," << floats(ag) << "," << floats(bg) << "," << floats(fg) << ","
     << floats(action) << "," << floats(Vector::Constant(1, r.reward)) << "," << r.terminal << "," << r.truncated << "," << floats(next_ag)
     << "\n";
}

ProgressLine::ProgressLine(std::ostream& log, std::string prefix, double period, long steps, long first, std::string unit)
    : log_(log), prefix_(std::move(prefix)), unit_(std::move(unit)), period_(period), steps_(steps), first_(first),
      start_(std::chrono::steady_clock::now()), last_(start_) {}

double ProgressLine::elapsed() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }

void ProgressLine::tick(long step, double success) {
  const auto now = std::chrono::steady_clock::now();
  if (std::chrono::duration<double>(now - last_).count() < period_ && step != steps_) return;
  last_ = now;
  const double rate = this->rate(step);
  log_ << "[" << prefix_ << "] " << unit_ << " " << step << "/" << steps_ << " (" << std::fixed << std::setprecision(1) << 100.0 * step / steps_
       << "%) | " << std::setprecision(0) << rate << " " << unit_ << "s/s | ETA " << duration((steps_ - step) / rate) << " | success "
       << std::setprecision(2) << success << std::defaultfloat << std::endl;
}

}  // namespace gcp::core
