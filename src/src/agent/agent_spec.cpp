#include "gcp_core/agent/agent_spec.h"

#include <cctype>

#include "gcp_core/util/types.h"

namespace gcp::core {

AgentSpec AgentSpec::parse(const std::string& name) {
  for (const char* suffix : {"_no_bg_her", "_no_fg_her"}) {
    const std::string sfx = suffix;
    if (name.size() <= sfx.size() || name.compare(name.size() - sfx.size(), sfx.size(), sfx) != 0) continue;
    AgentSpec s = parse(name.substr(0, name.size() - sfx.size()));
    if (!s.twoGoals()) throw UsageError("'" + name + "': the HER ablations " + sfx + " need a GCP agent (gcp_final, gcp2, ...)");
    if (!s.her_bg || !s.her_fg) throw UsageError("'" + name + "': one HER ablation per agent (_no_bg_her or _no_fg_her)");
    (sfx == "_no_bg_her" ? s.her_bg : s.her_fg) = false;
    s.name = name;
    return s;
  }
  AgentSpec s;
  s.name = name;
  if (name == "sac_her") {
    s.kind = Kind::SacHer;
    s.n = 0;
    return s;
  }
  if (name == "sac_her_seq") {
    s.kind = Kind::SacHerSeq;
    s.n = 1;
    return s;
  }
  if (name == "gcp_final") {
    s.n = 0;
    return s;
  }
  if (name.size() > 3 && name.compare(0, 3, "gcp") == 0) {
    const std::string digits = name.substr(3);
    bool ok = digits.size() <= 4 && digits[0] != '0';
    for (char c : digits) ok = ok && std::isdigit(static_cast<unsigned char>(c));
    if (ok && std::stoi(digits) >= 2) {
      s.n = std::stoi(digits);
      return s;
    }
  }
  throw UsageError("unknown agent '" + name + "'; expected sac_her, sac_her_seq, gcp_final or gcp<N> with N >= 2 (gcp2, gcp3, ...), "
                   "optionally with _no_bg_her or _no_fg_her (the paper's HER ablations)");
}

bool AgentSpec::relabel(const Eigen::Ref<const Matrix>& ag, int t, const HerConfig& her, Rng& rng, Vector& bg, Vector& fg) const {
  const bool rbg = her.relabel_bg && her_bg, rfg = her.relabel_fg && her_fg;
  if (!(rbg || rfg) || !rng.bernoulli(her.relabel_prob)) return false;
  const long tmax = ag.cols() - 1;
  if (!twoGoals()) {
    bg = fg = ag.col(rng.uniformInt(t + 1, tmax));
    return true;
  }
  const long t1 = rng.uniformInt(t + 1, tmax), t2 = rng.uniformInt(t + 1, tmax);
  if (rbg) bg = ag.col(std::min(t1, t2));
  if (rfg) fg = ag.col(std::max(t1, t2));
  return true;
}

HerConfig HerConfig::parse(const std::string& mode, float prob) {
  HerConfig h;
  h.relabel_prob = prob;
  if (!(prob >= 0.f && prob <= 1.f)) throw UsageError("her.relabel_prob must be in [0, 1]");
  if (mode == "both") return h;
  if (mode == "bg_only") {
    h.relabel_fg = false;
    return h;
  }
  if (mode == "fg_only") {
    h.relabel_bg = false;
    return h;
  }
  if (mode == "none") {
    h.relabel_bg = h.relabel_fg = false;
    return h;
  }
  throw UsageError("unknown her mode '" + mode + "'; expected both, bg_only, fg_only or none");
}

std::string HerConfig::mode() const {
  if (relabel_bg && relabel_fg) return "both";
  if (relabel_bg) return "bg_only";
  if (relabel_fg) return "fg_only";
  return "none";
}

}  // namespace gcp::core
