// the record of a run: one row per simulation step, as trajectory.csv holds it.
#ifndef HBAL_SCENARIO_TRAJECTORY_H_
#define HBAL_SCENARIO_TRAJECTORY_H_

#include <string>
#include <vector>

#include <Eigen/Core>

#include "model/robot.h"

namespace hbal {

struct Trajectory {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  int Column(const std::string& name) const;  // -1 if absent
};

// the columns of a run with up to k modes and these feet (README, "What a run writes")
std::vector<std::string> TrajectoryColumns(const Robot& robot, int k,
                                           const std::vector<int>& foot_list);

// the hinge and slide joints, in model order: a `theta_<name>` column each
std::vector<int> HingeJoints(const mjModel* m);

// v padded with NaN to k entries
void AppendPadded(std::vector<double>* row, const Eigen::VectorXd& v, int k);

}  // namespace hbal

#endif  // HBAL_SCENARIO_TRAJECTORY_H_
