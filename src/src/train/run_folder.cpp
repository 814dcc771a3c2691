#include "gcp_core/train/run_folder.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "gcp_core/env/registry.h"
#include "gcp_core/util/yaml_util.h"

namespace gcp::core {
namespace fs = std::filesystem;
namespace {
constexpr char kLegacyMagic[8] = {'G', 'C', 'P', 'C', 'K', 'P', 'T', '1'};

/// A checkpoint written before state files: magic, step, the learner's unversioned stream.
long loadLegacyCheckpoint(const std::string& path, Sac& sac) {
  std::ifstream is(path, std::ios::binary);
  if (!is) throw UsageError("cannot read checkpoint " + path);
  char magic[8];
  is.read(magic, sizeof magic);
  if (!is || !std::equal(magic, magic + 8, kLegacyMagic)) throw UsageError(path + " is not a gcp checkpoint");
  std::int64_t step = 0;
  is.read(reinterpret_cast<char*>(&step), sizeof step);
  sac.load(is);
  return step;
}
}  // namespace

void makeFolder(const std::string& dir, const std::string& what) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir))
    throw UsageError("cannot make the " + what + " " + dir + ": " + (ec ? ec.message() : "a file of that name is in the way") +
                     "; give a folder you can write");
}

RunFolderLock::RunFolderLock(const std::string& dir) {
  makeFolder(dir, "run folder");
  const std::string path = (fs::path(dir) / ".lock").string();
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw UsageError("cannot open " + path + ": " + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    ::close(fd_);
    throw UsageError("another process is training in " + dir + " (it holds " + path + "); wait for it or stop it first");
  }
}

RunFolderLock::~RunFolderLock() {
  if (fd_ >= 0) ::close(fd_);  // closing drops the lock
}

void saveCheckpoint(const std::string& path, const Sac& sac, const CheckpointInfo& info) {
  StateWriter w;
  w.pod(static_cast<std::int64_t>(info.step));
  w.str(info.env);
  w.str(info.agent);
  sac.save(w);
  writeStateFile(path, "policy", kPolicyVersion, w.data());
}

CheckpointInfo loadCheckpoint(const std::string& path, Sac& sac) {
  CheckpointInfo info;
  if (!isStateFile(path)) {
    info.step = loadLegacyCheckpoint(path, sac);
    return info;
  }
  StateReader r = readStateFile(path, "policy", kPolicyVersion);
  info.step = r.count("step", std::int64_t{1} << 62);
  info.env = r.str("environment name");
  info.agent = r.str("agent name");
  sac.load(r);
  r.expectEnd();
  return info;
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
  const std::string config = (dir / "config.yaml").string();
  try {
    r.config = TrainConfig::fromYaml(loadYamlFile(config));
  } catch (const YAML::Exception& e) {
    throw UsageError(config + " is not a run's configuration: " + e.what());
  } catch (const UsageError& e) {
    const std::string what = e.what();
    throw UsageError(what.find(config) == std::string::npos ? config + ": " + what : what);
  }
  selectPlanner(r.config.env_config, planner_type);
  Eigen::setNbThreads(r.config.threads);  // as the run's own evaluations were computed
  r.env = makeEnv(r.config.env_config);
  if (!planner) planner = makePlanner(r.config.env_config, *r.env);
  Rng unused(0);  // the checkpoint replaces the initial weights
  r.policy = std::make_unique<Policy>(AgentSpec::parse(r.config.agent), *r.env, std::move(planner), r.config.goal_deltas, r.config.sac, unused);
  r.checkpoint = checkpointPath(run, which);
  try {
    const CheckpointInfo info = loadCheckpoint(r.checkpoint, r.policy->sac());
    if ((!info.env.empty() && info.env != r.config.env) || (!info.agent.empty() && info.agent != r.config.agent))
      throw StateFileError(r.checkpoint + " was written by a run of " + info.agent + " on " + info.env + ", but " + run +
                           "/config.yaml is " + r.config.agent + " on " + r.config.env);
    r.step = info.step;
  } catch (const StateFileError& e) {
    const std::string prev = r.checkpoint + ".prev";
    throw StateFileError(std::string(e.what()) + (fs::exists(prev) ? "; the one before it is " + prev + " (--checkpoint " + prev + ")" : ""));
  }
  return r;
}

}  // namespace gcp::core
