#include "model/robot.h"

#include <array>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>
#include <sstream>
#include <utility>

#include "model/error.h"
#include "model/mujoco_memory.h"
#include "model/names.h"

namespace hbal {
namespace {

std::string OneLine(std::string text) {
  for (char& c : text) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

void ThrowMujocoError(const char* message) {
  throw Error("mujoco: " + OneLine(message));
}

}  // namespace

std::string ObjectName(const mjModel* m, mjtObj type, int id, const std::string& fallback) {
  const char* name = mj_id2name(m, type, id);
  return name ? name : fallback + std::to_string(id);
}

// warnings reach the caller through mjData.warning; mujoco would print them to stdout
static void IgnoreMujocoWarning(const char*) {}

void InstallMujocoHooks() {
  mju_user_error = ThrowMujocoError;
  mju_user_warning = IgnoreMujocoWarning;
  InstallMujocoBlockReuse();
}

Robot::Robot(MjModelPtr model, std::string path)
    : model_(std::move(model)), data_(mj_makeData(model_.get())), path_(std::move(path)) {
  if (!data_) throw Error(path_ + ": mujoco could not allocate mjData");
}

Robot Robot::Load(const std::string& mjcf_path) {
  InstallMujocoHooks();
  if (!std::ifstream(mjcf_path).good()) {
    throw Error(mjcf_path + ": cannot open file");
  }
  std::array<char, 1000> error{};
  mjModel* model = mj_loadXML(mjcf_path.c_str(), nullptr, error.data(), error.size());
  if (!model) {
    throw Error(mjcf_path + ": " + OneLine(error.data()));
  }
  return Robot(MjModelPtr(model), mjcf_path);
}

Robot Robot::FromXml(const std::string& xml, const std::string& name,
                     const std::string& vfs_file) {
  InstallMujocoHooks();
  // mujoco 2.2 reads in-memory files through a virtual file system (2 MB: on the heap)
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* file = vfs_file.c_str();
  if (mj_makeEmptyFileVFS(vfs.get(), file, static_cast<int>(xml.size())) != 0) {
    throw Error(name + ": mujoco could not hold the model text");
  }
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), file)], xml.data(), xml.size());
  std::array<char, 1000> error{};
  mjModel* model = mj_loadXML(file, vfs.get(), error.data(), error.size());
  mj_deleteVFS(vfs.get());
  if (!model) throw Error(name + ": " + OneLine(error.data()));
  return Robot(MjModelPtr(model), name);
}

double Robot::TotalMass() const {
  double mass = 0;
  for (int b = 1; b < model_->nbody; ++b) mass += model_->body_mass[b];
  return mass;
}

std::vector<std::string> Robot::BodyNames() const {
  std::vector<std::string> names;
  for (int b = 1; b < model_->nbody; ++b) names.push_back(BodyName(b));
  return names;
}

std::string Robot::BodyName(int id) const {
  return ObjectName(model_.get(), mjOBJ_BODY, id, "body");
}

std::string Robot::DofName(int dof) const {
  int joint = model_->dof_jntid[dof];
  const std::string joint_name = ObjectName(model_.get(), mjOBJ_JOINT, joint, "joint");
  int first = model_->jnt_dofadr[joint];
  int count = 1;
  if (model_->jnt_type[joint] == mjJNT_FREE) count = 6;
  if (model_->jnt_type[joint] == mjJNT_BALL) count = 3;
  if (count == 1) return joint_name;
  static const char* kFreeSuffix[6] = {"x", "y", "z", "rx", "ry", "rz"};
  static const char* kBallSuffix[3] = {"rx", "ry", "rz"};
  const char* suffix = count == 6 ? kFreeSuffix[dof - first] : kBallSuffix[dof - first];
  return joint_name + "." + suffix;
}

int Robot::BodyId(const std::string& name) const {
  int id = mj_name2id(model_.get(), mjOBJ_BODY, name.c_str());
  if (id <= 0) {
    throw Error(path_ + ": unknown body '" + name + "'; bodies: " + JoinNames(BodyNames()));
  }
  return id;
}

std::vector<int> Robot::BodyIds(const std::vector<std::string>& names) const {
  std::vector<int> ids;
  for (const std::string& name : names) {
    int id = BodyId(name);
    for (int other : ids) {
      if (other == id) throw Error(path_ + ": body '" + name + "' listed twice");
    }
    ids.push_back(id);
  }
  return ids;
}

std::vector<std::string> Robot::KeyframeNames() const {
  std::vector<std::string> names;
  for (int k = 0; k < model_->nkey; ++k) {
    const char* name = mj_id2name(model_.get(), mjOBJ_KEY, k);
    if (name) names.push_back(name);
  }
  return names;
}

Eigen::VectorXd Robot::PoseQpos(const std::string& pose_name) const {
  const mjModel* m = model_.get();
  if (pose_name == "default") return Eigen::Map<const Eigen::VectorXd>(m->qpos0, m->nq);
  int key = mj_name2id(m, mjOBJ_KEY, pose_name.c_str());
  if (key < 0) {
    std::vector<std::string> names = KeyframeNames();
    names.push_back("default");
    throw Error(path_ + ": unknown pose '" + pose_name + "'; poses: " + JoinNames(names));
  }
  return Eigen::Map<const Eigen::VectorXd>(m->key_qpos + key * m->nq, m->nq);
}

}  // namespace hbal
