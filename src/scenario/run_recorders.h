// the measurements every run makes besides its expectations' (scenario/expectations/): each a
// recorder and its fields of summary.json. and the trajectory, row by row.
#ifndef HBAL_SCENARIO_RUN_RECORDERS_H_
#define HBAL_SCENARIO_RUN_RECORDERS_H_

#include <memory>
#include <vector>

#include "scenario/recorder.h"
#include "scenario/simulation.h"

namespace hbal {

// the qp solves and their failures, the controller's timing, the joints at an end of their
// range, the largest torque, each push against its ankle-strategy bound
const std::vector<std::unique_ptr<Measurement>>& RunMeasurements();

// trajectory.csv's rows as the run makes them (trajectory.h): the columns to
// callbacks.on_columns at the start, every row to on_row, and all of them kept in
// RunResult::trajectory when callbacks.keep_trajectory
std::unique_ptr<Recorder> MakeTrajectoryRecorder(const RunCallbacks& callbacks);

}  // namespace hbal

#endif  // HBAL_SCENARIO_RUN_RECORDERS_H_
