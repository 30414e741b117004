#include "model/pose/named_pose.h"

#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "model/floor_contact.h"
#include "model/pose/pose_ik.h"
#include "model/pose/stand_pose.h"
#include "model/util/error.h"
#include "model/util/input_file.h"

namespace hbal {

namespace {

// τ₀ (model/holding_torque.cc) needs actuators: the file named before it is asked for
void RequireActuators(const Robot& robot) {
  if (robot.nu() > 0) return;
  throw Error(robot.path() + ": the model has no actuators: a pose is held by their torques (add "
              "a motor per joint in <actuator>)");
}

}  // namespace

bool PoseOptions::IsStand() const { return qpos_file.empty() && pose == kStandPoseName; }

std::string PoseLabel(const PoseOptions& options) {
  std::string label = options.qpos_file.empty() ? options.pose : options.qpos_file;
  char text[96];
  if (!options.com_shift.empty()) {
    std::snprintf(text, sizeof(text), " com_shift %g,%g,%g", options.com_shift[0],
                  options.com_shift[1], options.com_shift[2]);
    label += text;
  }
  if (options.torso_pitch != 0) {
    std::snprintf(text, sizeof(text), " torso_pitch %g", options.torso_pitch);
    label += text;
  }
  if (options.knee_bend != 0 || (options.IsStand() && options.knee_bend_given)) {
    std::snprintf(text, sizeof(text), " knee_bend %g", options.knee_bend);
    label += text;
  }
  return label;
}

Eigen::VectorXd ReadQposFile(const std::string& path, int nq) {
  const std::string text = ReadInputFile(path);  // a regular file: never a wait on a FIFO
  nlohmann::json value;
  // the values read so far at depth 1: on an error, the index of the entry at fault
  int entries = 0;
  auto count = [&entries](int depth, nlohmann::json::parse_event_t event, nlohmann::json&) {
    if (depth == 1 && (event == nlohmann::json::parse_event_t::value ||
                       event == nlohmann::json::parse_event_t::array_end ||
                       event == nlohmann::json::parse_event_t::object_end)) {
      ++entries;
    }
    return true;
  };
  try {
    value = nlohmann::json::parse(text, count);
  } catch (const nlohmann::json::out_of_range& e) {
    // a number past the range of a double: 1e999
    throw Error(path + ": entry " + std::to_string(entries) + " is not a finite number (" +
                e.what() + ")");
  } catch (const nlohmann::json::exception& e) {
    throw Error(path + ": not valid json: " + e.what());
  }
  if (!value.is_array() || static_cast<int>(value.size()) != nq) {
    throw Error(path + ": must be a json array of nq = " + std::to_string(nq) + " numbers");
  }
  Eigen::VectorXd qpos(nq);
  for (int i = 0; i < nq; ++i) {
    // nlohmann reads NaN as null: both are refused here
    if (!value[i].is_number() || !std::isfinite(value[i].get<double>())) {
      throw Error(path + ": entry " + std::to_string(i) + " is not a finite number");
    }
    qpos[i] = value[i].get<double>();
  }
  return qpos;
}

void CheckPoseContacts(const Robot& robot, const Eigen::VectorXd& qpos,
                       const std::vector<int>& bodies, const PoseOptions& options) {
  MjDataPtr scratch = robot.MakeData();
  try {
    CheckContactsOnFloor(robot.model(), scratch.get(), qpos, bodies);
  } catch (const Error& e) {
    // a generated stand pose already stands: no hint to try it
    throw Error("--contacts at pose " + PoseLabel(options) + ": " + e.what() +
                (options.IsStand() ? "" : "; --pose stand builds a pose standing on them"));
  }
  if (!bodies.empty()) RequireActuators(robot);  // τ₀ next
}

Eigen::VectorXd ResolvePoseOptions(Robot& robot, const PoseOptions& options,
                                   const std::vector<std::string>& contacts) {
  // a keyframe named stand is the model's own: it wins over the generated pose
  const bool stand = options.IsStand() && mj_name2id(robot.model(), mjOBJ_KEY, kStandPoseName) < 0;
  Eigen::VectorXd qpos;
  if (stand) {
    RequireActuators(robot);  // the stand pose holds τ₀
    StandOptions stand;
    if (options.knee_bend_given) stand.knee_bend = options.knee_bend;
    stand.roles.torso = options.torso;
    stand.roles.knees = options.knees;
    qpos = FindStandPose(robot, robot.BodyIds(contacts), stand).qpos;
  } else {
    qpos = options.qpos_file.empty() ? robot.PoseQpos(options.pose)
                                     : ReadQposFile(options.qpos_file, robot.nq());
  }
  const bool knee_target = options.knee_bend != 0 && !stand;
  if (options.com_shift.empty() && options.torso_pitch == 0 && !knee_target) return qpos;
  if (!options.qpos_file.empty()) throw Error("--qpos-file cannot take a pose ik target");
  if (!std::isfinite(options.torso_pitch) || !std::isfinite(options.knee_bend)) {
    throw Error("--torso-pitch and --knee-bend must be finite");
  }
  PoseSpec spec;
  spec.from = options.pose;
  if (stand) spec.from_qpos = qpos;
  if (!options.com_shift.empty()) {
    if (options.com_shift.size() != 3) throw Error("--com-shift needs three numbers, x,y,z");
    spec.com_shift =
        Eigen::Vector3d(options.com_shift[0], options.com_shift[1], options.com_shift[2]);
    if (!spec.com_shift.allFinite()) throw Error("--com-shift must be three finite numbers");
  }
  spec.torso_pitch = options.torso_pitch;
  spec.knee_bend = knee_target ? options.knee_bend : 0;
  spec.fixed = contacts;
  spec.roles.torso = options.torso;
  spec.roles.knees = options.knees;
  return SolvePoseIk(robot, spec).qpos;
}

}  // namespace hbal
