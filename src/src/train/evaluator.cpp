#include "gcp_core/train/evaluator.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "gcp_core/agent/xgc.h"
#include "gcp_core/train/episode_driver.h"
#include "gcp_core/util/yaml_util.h"

namespace gcp::core {
namespace {
std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  bool quoted = false;
  for (char c : line) {
    if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      out.push_back(cur);
      cur.clear();
    } else if (c != '\r') {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

}  // namespace


EpisodeOutcome runEpisode(StepSource& source, const Env& rules, Policy& policy, const EvalCase& c, Rng& rng, bool deterministic,
                          bool record, TrainObserver* observer) {
  EpisodeOutcome o;
  EpisodeDriver d(source, rules, policy.planner(), policy.spec());
  try {
    d.resetTo(c);
  } catch (const PlanRefused& e) {  // no plan from the case's start: the episode fails without a step
    o.refusal = e.what();
    return o;
  }
  std::vector<Vector> cols;
  bool failed = false;
  const Vector fg0 = d.conditioning().second;  // MC(0, N) ends at this goal's terminal, as the critic's target does
  const float gamma = policy.sac().config().gamma;
  float discount = 1.f;
  bool mc_open = true;
  for (int t = 0; t < rules.maxEpisodeSteps(); ++t) {
    const auto [bg, fg] = d.conditioning();
    const Vector a = policy.act(d.obs(), d.achievedGoal(), bg, fg, deterministic, rng);
    if (record || t == 0) {  // with the critic's value of the action taken: where along the way the policy loses hope
      const float q = policy.q(d.obs(), d.achievedGoal(), bg, fg, a);
      if (t == 0) o.value0 = q;
      if (record) {
        Vector col(d.obs().size() + 2 * bg.size() + a.size() + 1);
        col << d.obs(), bg, fg, a, q;
        cols.push_back(col);
      }
    }
    d.send(a);
    const StepResult& r = d.receive(observer);
    if (mc_open) {
      o.mc_return += discount * xgcReward(rules, r.achieved_path, r.obs, bg);
      discount *= gamma;
      mc_open = !xgcTerminal(rules, r.achieved_path, r.obs, fg0);
    }
    o.ret += r.reward;
    ++o.steps;
    if (o.time_to_goal < 0 && rules.reached(r.achieved_path, d.envGoal())) o.time_to_goal = t + 1;
    failed = failed || rules.failed(r.obs);
    if (!d.refusal().empty()) o.refusal = d.refusal();
    if (d.ended()) break;
    o.switches += d.switched() ? 1 : 0;
  }
  o.success = o.time_to_goal > 0 && !failed;
  if (record && !cols.empty()) {
    o.trajectory.resize(cols[0].size(), static_cast<Eigen::Index>(cols.size()));
    for (std::size_t i = 0; i < cols.size(); ++i) o.trajectory.col(static_cast<Eigen::Index>(i)) = cols[i];
  }
  return o;
}

EpisodeOutcome runEpisode(Env& env, Policy& policy, const EvalCase& c, Rng& rng, bool deterministic, bool record) {
  LocalStepSource local(env);  // every episode starts from the case
  return runEpisode(local, env, policy, c, rng, deterministic, record);
}

EvalSummary evaluate(Env& env, Policy& policy, const std::vector<EvalCase>& cases, int episodes_per_case, Rng& rng,
                     bool deterministic, std::vector<EpisodeOutcome>* outcomes, bool record,
                     const std::function<void(long, double)>& progress, const std::function<void(const EpisodeOutcome&)>& each) {
  EvalSummary s;
  s.episodes_per_case = episodes_per_case;
  double ttg = 0;
  int ok = 0;
  for (const auto& c : cases)
    for (int k = 0; k < episodes_per_case; ++k) {
      EpisodeOutcome o = runEpisode(env, policy, env.evalVariant(c, rng), rng, deterministic, record);
      ++s.episodes;
      s.mean_return += o.ret;
      s.value0.push_back(o.value0);
      s.mc_return.push_back(o.mc_return);
      if (o.success) {
        ++ok;
        ttg += o.time_to_goal;
      }
      if (each) each(o);
      if (outcomes != nullptr) outcomes->push_back(std::move(o));
      if (progress) progress(s.episodes, static_cast<double>(ok) / s.episodes);
    }
  if (s.episodes > 0) {
    s.success_rate = static_cast<double>(ok) / s.episodes;
    s.mean_return /= s.episodes;
  }
  s.mean_time_to_goal = ok > 0 ? ttg / ok : std::numeric_limits<double>::quiet_NaN();
  return s;
}

ResultsCsv::ResultsCsv(const std::string& path, const std::vector<EvalCase>& cases, int episodes_per_case)
    : out_(path), cases_(cases), per_case_(episodes_per_case) {
  if (!out_) throw UsageError("cannot write " + path);
  if (per_case_ < 1) throw UsageError("results.csv needs at least one episode per case");
  out_ << "case,episode,start,goal,success,steps,time_to_goal,return,goal_switches" << std::endl;
}

void ResultsCsv::add(const EpisodeOutcome& o) {
  auto vec = [](const Vector& v) {
    std::ostringstream s;
    for (Eigen::Index i = 0; i < v.size(); ++i) s << (i ? " " : "") << v[i];
    return s.str();
  };
  const std::size_t ci = static_cast<std::size_t>(rows_ / per_case_);
  if (ci >= cases_.size())
    throw std::logic_error("ResultsCsv: more episodes than the cases' " + std::to_string(cases_.size() * per_case_));
  out_ << ci << "," << rows_ % per_case_ << "," << vec(cases_[ci].start) << "," << vec(cases_[ci].goal) << ","
       << (o.success ? 1 : 0) << "," << o.steps << "," << o.time_to_goal << "," << o.ret << "," << o.switches
       << std::endl;  // flushed: kept on a crash
  ++rows_;
}

void writeResults(const std::string& path, const std::vector<EvalCase>& cases, int episodes_per_case,
                  const std::vector<EpisodeOutcome>& outcomes) {
  ResultsCsv res(path, cases, episodes_per_case);
  for (const auto& o : outcomes) res.add(o);
}

std::vector<EvalCase> readCases(const std::string& path, const Env& env) {
  std::ifstream in(path);
  if (!in) throw UsageError("cannot read case file " + path);
  return readCases(in, path, env);
}

std::vector<EvalCase> readCases(std::istream& in, const std::string& path, const Env& env) {
  std::string line;
  if (!std::getline(in, line)) throw UsageError(path + " is empty; expected a header with columns start and goal");
  const auto header = splitCsv(line);
  int is = -1, ig = -1;
  for (std::size_t i = 0; i < header.size(); ++i) {
    std::string h = header[i];
    h.erase(0, h.find_first_not_of(' '));
    h.erase(h.find_last_not_of(' ') + 1);
    if (h == "start") is = static_cast<int>(i);
    if (h == "goal") ig = static_cast<int>(i);
  }
  if (is < 0 || ig < 0) throw UsageError(path + ": header must name the columns start and goal, got '" + line + "'");
  std::vector<EvalCase> cases;
  for (int row = 2; std::getline(in, line); ++row) {
    if (line.find_first_not_of(" \r") == std::string::npos) continue;
    const auto f = splitCsv(line);
    const std::string where = path + " line " + std::to_string(row);
    if (static_cast<int>(f.size()) <= std::max(is, ig)) throw UsageError(where + ": expected " + std::to_string(header.size()) + " columns");
    EvalCase c{parseVector(f[is], where + " start"), parseVector(f[ig], where + " goal")};
    if (c.start.size() != env.startDim())
      throw UsageError(where + ": start has " + std::to_string(c.start.size()) + " values, " + env.name() + " expects " +
                             std::to_string(env.startDim()) + " (" + env.startConvention() + ")");
    if (c.goal.size() != env.goalDim())
      throw UsageError(where + ": goal has " + std::to_string(c.goal.size()) + " values, " + env.name() + " expects " +
                             std::to_string(env.goalDim()));
    try {  // every case is checked before any runs, so a bad one late in the file costs nothing
      env.checkCase(c.start, c.goal);
    } catch (const UsageError& e) {
      throw UsageError(where + ": " + e.what());
    }
    cases.push_back(c);
  }
  if (cases.empty()) throw UsageError(path + " has no cases");
  return cases;
}

}  // namespace gcp::core
