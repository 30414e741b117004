// a loaded mjcf model with its scratch data, and name look-ups that fail with clear errors.
#ifndef HBAL_MODEL_ROBOT_H_
#define HBAL_MODEL_ROBOT_H_

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

namespace hbal {

struct MjModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct MjDataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using MjModelPtr = std::unique_ptr<mjModel, MjModelDeleter>;
using MjDataPtr = std::unique_ptr<mjData, MjDataDeleter>;

// an object's name in the model, or `fallback` and its id when it has none ("joint12")
std::string ObjectName(const mjModel* m, mjtObj type, int id, const std::string& fallback);

// what a load compiles
struct LoadOptions {
  // false: the model's own text compiled without its textures (model/mjcf_textures.h), for a
  // robot that is never drawn; where that text does not compile, the file as it is (so errors
  // name its lines). the physics is the same; a texture file is not read either, so one
  // missing is reported by the loads that keep textures (the pictures')
  bool textures = true;
};

class Robot {
 public:
  // loads an mjcf file; throws Error with mujoco's parser message (file and line)
  static Robot Load(const std::string& mjcf_path, const LoadOptions& options = {});
  // compiles mjcf text held in memory; `name` stands for the file in errors and path().
  // vfs_file: the name mujoco gives the text; relative paths in it (an <include>, meshdir)
  // resolve against its folder
  static Robot FromXml(const std::string& xml, const std::string& name,
                       const std::string& vfs_file = "robot.xml",
                       const LoadOptions& options = {});

  // a copy of a model compiled elsewhere (a user's own loop); `name` stands for the file
  static Robot FromModel(const mjModel* m, const std::string& name);

  const mjModel* model() const { return model_.get(); }
  mjModel* mutable_model() { return model_.get(); }
  // scratch data owned by this robot, for the functions that take a Robot& (a const Robot
  // cannot be written through); not for concurrent use
  mjData* data() { return data_.get(); }
  MjDataPtr MakeData() const { return MjDataPtr(mj_makeData(model_.get())); }
  const std::string& path() const { return path_; }

  int nq() const { return model_->nq; }
  int nv() const { return model_->nv; }
  int nu() const { return model_->nu; }
  double TotalMass() const;

  // body names without the world body, in id order
  std::vector<std::string> BodyNames() const;
  // throws Error listing the valid names when the body does not exist
  int BodyId(const std::string& name) const;
  std::vector<int> BodyIds(const std::vector<std::string>& names) const;
  std::string BodyName(int id) const;
  // name of the joint that owns a dof
  std::string DofName(int dof) const;

  // qpos of a keyframe, or the model's qpos0 for "default"; throws listing the keyframes
  Eigen::VectorXd PoseQpos(const std::string& pose_name) const;
  std::vector<std::string> KeyframeNames() const;

 private:
  Robot(MjModelPtr model, std::string path);

  MjModelPtr model_;
  MjDataPtr data_;
  std::string path_;
};

// installs mujoco's hooks: an error handler that throws Error instead of exiting the process,
// a silent warning handler (mjData.warning counts them) and the reuse of its large blocks
// (model/mujoco_memory.h)
void InstallMujocoHooks();

}  // namespace hbal

#endif  // HBAL_MODEL_ROBOT_H_
