#pragma once
#include <mujoco/mujoco.h>

#include <memory>
#include <string>

namespace gcp::core {

/// One MuJoCo model and its simulation data, owned together (movable, not copyable).
class MujocoSim {
 public:
  /// Compile an MJCF document held in memory; `name` is used in error messages. Throws UsageError with
  /// MuJoCo's message on a bad model.
  static MujocoSim fromXmlString(const std::string& xml, const std::string& name);
  /// Load an MJCF file (relative includes and meshes resolve from its folder). Throws UsageError naming
  /// the file when it is missing or does not compile.
  static MujocoSim fromFile(const std::string& path);

  mjModel* model() const { return model_.get(); }
  mjData* data() const { return data_.get(); }
  /// Back to the model's initial state (qpos0, zero velocities, zero controls).
  void resetData() const { mj_resetData(model_.get(), data_.get()); }
  /// Index of a named body / joint; throws UsageError when the model has none by that name.
  int bodyId(const std::string& name) const;
  int jointId(const std::string& name) const;

 private:
  struct ModelDelete {
    void operator()(mjModel* m) const { mj_deleteModel(m); }
  };
  struct DataDelete {
    void operator()(mjData* d) const { mj_deleteData(d); }
  };
  std::unique_ptr<mjModel, ModelDelete> model_;
  std::unique_ptr<mjData, DataDelete> data_;
};

}  // namespace gcp::core
