#include "gcp_core/train/run_folder.h"

#include <filesystem>
#include <fstream>

#include "gcp_core/env/registry.h"
#include "gcp_core/util/yaml_util.h"

namespace gcp::core {
namespace fs = std::filesystem;
namespace {
constexpr char kMagic[8] = {'G', 'C', 'P', 'C', 'K', 'P', 'T', '1'};
}  // namespace

void saveCheckpoint(const std::string& path, const Sac& sac, long step) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream os(tmp, std::ios::binary);
    if (!os) throw UsageError("cannot write checkpoint " + tmp);
    os.write(kMagic, sizeof kMagic);
    const std::int64_t s = step;
    os.write(reinterpret_cast<const char*>(&s), sizeof s);
    sac.save(os);
    if (!os) throw UsageError("writing checkpoint " + tmp + " failed (disk full?)");
  }
  fs::rename(tmp, path);
}

long loadCheckpoint(const std::string& path, Sac& sac) {
  std::ifstream is(path, std::ios::binary);
  if (!is) throw UsageError("cannot read checkpoint " + path);
  char magic[8];
  is.read(magic, sizeof magic);
  if (!is || !std::equal(magic, magic + 8, kMagic)) throw UsageError(path + " is not a gcp checkpoint");
  std::int64_t step = 0;
  is.read(reinterpret_cast<char*>(&step), sizeof step);
  sac.load(is);
  return step;
}

std::string checkpointPath(const std::string& run, const std::string& which) {
  const std::string path = which == "latest" ? run + "/checkpoint.bin" : which == "best" ? run + "/best.bin" : which;
  if (which == "best" && !std::ifstream(path))
    throw UsageError(path + " does not exist: the run was made before best.bin was kept; use --checkpoint latest");
  return path;
}

LoadedRun loadRun(const std::string& run, const std::string& which, const std::string& planner_type, std::unique_ptr<Planner> planner) {
  const fs::path dir(run);
  if (!fs::exists(dir / "config.yaml")) throw UsageError(run + " has no config.yaml; is it a gcp_train run folder?");
  LoadedRun r;
  r.config = TrainConfig::fromYaml(loadYamlFile((dir / "config.yaml").string()));
  selectPlanner(r.config.env_config, planner_type);
  Eigen::setNbThreads(r.config.threads);  // as the run's own evaluations were computed
  r.env = makeEnv(r.config.env_config);
  if (!planner) planner = makePlanner(r.config.env_config, *r.env);
  Rng unused(0);  // the checkpoint replaces the initial weights
  r.policy = std::make_unique<Policy>(AgentSpec::parse(r.config.agent), *r.env, std::move(planner), r.config.goal_deltas, r.config.sac, unused);
  r.checkpoint = checkpointPath(run, which);
  r.step = loadCheckpoint(r.checkpoint, r.policy->sac());
  return r;
}

}  // namespace gcp::core
