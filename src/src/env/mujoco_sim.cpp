#include "gcp_core/env/mujoco_sim.h"

#include <cstring>
#include <filesystem>

#include "gcp_core/util/types.h"

namespace gcp::core {
namespace {
constexpr int kErrorSize = 1000;
}  // namespace

MujocoSim MujocoSim::fromXmlString(const std::string& xml, const std::string& name) {
  // MuJoCo 2.2 compiles XML from files only; a virtual file system holds the document in memory.
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const std::string file = name + ".xml";
  if (mj_makeEmptyFileVFS(vfs.get(), file.c_str(), static_cast<int>(xml.size())) != 0)
    throw UsageError("MuJoCo: cannot hold model " + name + " in memory");
  const int i = mj_findFileVFS(vfs.get(), file.c_str());
  std::memcpy(vfs->filedata[i], xml.data(), xml.size());
  char err[kErrorSize] = "";
  mjModel* m = mj_loadXML(file.c_str(), vfs.get(), err, kErrorSize);
  mj_deleteVFS(vfs.get());
  if (m == nullptr) throw UsageError("MuJoCo could not compile the generated model " + name + ": " + err);
  MujocoSim s;
  s.model_.reset(m);
  s.data_.reset(mj_makeData(m));
  return s;
}

MujocoSim MujocoSim::fromFile(const std::string& path) {
  if (!std::filesystem::exists(path))
    throw UsageError("MuJoCo model " + path + " not found (Debian package libmujoco-samples ships the sample models)");
  char err[kErrorSize] = "";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, err, kErrorSize);
  if (m == nullptr) throw UsageError("MuJoCo could not load " + path + ": " + err);
  MujocoSim s;
  s.model_.reset(m);
  s.data_.reset(mj_makeData(m));
  return s;
}

int MujocoSim::bodyId(const std::string& name) const {
  const int id = mj_name2id(model_.get(), mjOBJ_BODY, name.c_str());
  if (id < 0) throw UsageError("MuJoCo model has no body named '" + name + "'");
  return id;
}

int MujocoSim::jointId(const std::string& name) const {
  const int id = mj_name2id(model_.get(), mjOBJ_JOINT, name.c_str());
  if (id < 0) throw UsageError("MuJoCo model has no joint named '" + name + "'");
  return id;
}

}  // namespace gcp::core
