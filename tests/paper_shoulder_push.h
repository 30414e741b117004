// the paper's shoulder push (IV-C-1) on the paper-class robot, as scenarios/paper/
// push_shoulder_kK.yaml gives it: 200 N from the back at the right shoulder for 0.1 s, `duration`
// s, at order k. for the tests that need the run itself
#ifndef HBAL_TESTS_PAPER_SHOULDER_PUSH_H_
#define HBAL_TESTS_PAPER_SHOULDER_PUSH_H_

#include <string>

#include "scenario/scenario.h"
#include "temp_dir.h"
#include "test_paths.h"

namespace hbal::testing {

inline Scenario PaperShoulderPush(int order, double duration = 3) {
  const ScopedTempDir folder("shoulder_push");
  return LoadScenario(folder.Write(
      "shoulder.yaml", "name: shoulder\nrobot: " + RepoPath("mjcf/humanoid_paper.xml") +
                           "\nduration: " + std::to_string(duration) +
                           "\ninitial_pose: upright\ncontrollers:\n"
                           "  - {nominal_pose: upright, contacts: [left_foot, right_foot], "
                           "order: " + std::to_string(order) +
                           "}\npushes:\n  - {body: chest, force: [200, 0, 0], "
                           "start: 0.1, end: 0.2, point: [0, -0.17, 0.325]}\n"));
}

}  // namespace hbal::testing

#endif  // HBAL_TESTS_PAPER_SHOULDER_PUSH_H_
