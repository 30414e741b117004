// the threads of a derivation: a scratch mjData for each, made once and reused, and the loop
// that shares independent evaluations among them.
#ifndef HBAL_REDUCTION_DERIVE_WORKSPACE_H_
#define HBAL_REDUCTION_DERIVE_WORKSPACE_H_

#include <functional>
#include <vector>

#include <mujoco/mujoco.h>

#include "model/robot.h"

namespace hbal {

// the robot's own scratch data and threads − 1 more. mj_makeData of robot A takes 3-4 ms (its
// 11 MB stack), as long as a whole derivation: make a workspace once and pass it to every
// DeriveReducedModel. a workspace belongs to its robot and is used by one derivation at a time.
class DeriveWorkspace {
 public:
  // threads: 0 for every core the machine has (std::thread::hardware_concurrency)
  explicit DeriveWorkspace(Robot& robot, int threads = 0);

  int threads() const { return static_cast<int>(data_.size()); }
  const std::vector<mjData*>& data() const { return data_; }
  const Robot& robot() const { return *robot_; }

 private:
  const Robot* robot_;
  std::vector<MjDataPtr> own_;
  std::vector<mjData*> data_;  // [0]: robot.data()
};

// work(i, d) for every i in [0, n), each on one of the threads of data (d: that thread's scratch
// data; the caller's thread is one of them), taking the next i as each finishes. each i must
// write only its own results: they are then the same for any number of threads. when some throw,
// the exception of the smallest such i is rethrown, after all have finished.
void ParallelFor(int n, const std::vector<mjData*>& data,
                 const std::function<void(int i, mjData* d)>& work);

}  // namespace hbal

#endif  // HBAL_REDUCTION_DERIVE_WORKSPACE_H_
