#include "model/robot.h"

#include <array>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <utility>

#include "model/mjcf_textures.h"
#include "model/mujoco3_only.h"
#include "model/mujoco_compat.h"
#include "model/util/error.h"
#include "model/util/input_file.h"
#include "model/util/mujoco_memory.h"
#include "model/util/names.h"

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

namespace {

// compiles mjcf text under a file name in mujoco's virtual file system (2 MB: on the heap);
// nullptr and mujoco's message in *error when it does not compile
MjModelPtr CompileText(const std::string& xml, const std::string& file_name, std::string* error) {
  struct VfsDeleter {
    void operator()(mjVFS* vfs) const {
      mj_deleteVFS(vfs);
      delete vfs;
    }
  };
  std::unique_ptr<mjVFS, VfsDeleter> vfs(new mjVFS);
  mj_defaultVFS(vfs.get());
  const char* file = file_name.c_str();
  if (!mjcompat::AddVfsBuffer(vfs.get(), file, xml.data(), static_cast<int>(xml.size()))) {
    *error = "mujoco could not hold the model text";
    return nullptr;
  }
  std::array<char, 1000> message{};
  mjModel* model = mj_loadXML(file, vfs.get(), message.data(), message.size());
  if (!model) *error = OneLine(message.data());
  return MjModelPtr(model);
}

// the text compiled without its textures, or nullptr where that is the text itself or does
// not compile (the caller's own compile then reports what is wrong with the text)
MjModelPtr CompileWithoutTextures(const std::string& xml, const std::string& file_name) {
  const std::string blank = BlankTextures(xml);
  if (blank == xml || file_name.size() >= mjcompat::kMaxVfsName) return nullptr;
  std::string error;
  try {
    return CompileText(blank, file_name, &error);
  } catch (const Error&) {
    return nullptr;
  }
}

}  // namespace

Robot Robot::Load(const std::string& mjcf_path, const LoadOptions& options) {
  InstallMujocoHooks();
  // a regular file (a FIFO would block mujoco's read); mujoco opens it again by its path
  const std::string text = ReadInputFile(mjcf_path);
  if (!options.textures) {
    // under its own path: its includes and meshes resolve as they do from the file
    const std::string path = std::filesystem::absolute(mjcf_path).lexically_normal().string();
    if (MjModelPtr model = CompileWithoutTextures(text, path)) {
      return Robot(std::move(model), mjcf_path);
    }
  }
  std::array<char, 1000> error{};
  mjModel* model = mj_loadXML(mjcf_path.c_str(), nullptr, error.data(), error.size());
  if (!model) {
    if (!mjcompat::kMujoco3) {
      if (auto needs = NeedsMujoco3(mjcf_path, error.data(), mj_versionString())) {
        throw Error(*needs);
      }
    }
    throw Error(mjcf_path + ": " + OneLine(error.data()));
  }
  return Robot(MjModelPtr(model), mjcf_path);
}

Robot Robot::FromModel(const mjModel* m, const std::string& name) {
  if (!m) throw Error(name + ": no model (nullptr)");
  InstallMujocoHooks();
  MjModelPtr copy(mj_copyModel(nullptr, m));
  if (!copy) throw Error(name + ": mujoco could not copy the model");
  return Robot(std::move(copy), name);
}

Robot Robot::FromXml(const std::string& xml, const std::string& name,
                     const std::string& vfs_file, const LoadOptions& options) {
  InstallMujocoHooks();
  if (!options.textures) {
    if (MjModelPtr model = CompileWithoutTextures(xml, vfs_file)) {
      return Robot(std::move(model), name);
    }
  }
  std::string error;
  MjModelPtr model = CompileText(xml, vfs_file, &error);
  if (!model) {
    if (!mjcompat::kMujoco3) {
      if (auto needs = NeedsMujoco3(name, error, mj_versionString())) throw Error(*needs);
    }
    throw Error(name + ": " + error);
  }
  return Robot(std::move(model), name);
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
