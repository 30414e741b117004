// the torque optimisation's qp backends, registered once (qp_backends.cc): the scenario loader,
// the run's setup and the solver check find them here by name. add a backend to that list.
#ifndef HBAL_QP_QP_BACKENDS_H_
#define HBAL_QP_QP_BACKENDS_H_

#include <memory>
#include <string>
#include <vector>

#include "qp/qp.h"

namespace hbal {

// the registered names, the default first
const std::vector<std::string>& QpBackendNames();
bool IsQpBackend(const std::string& name);
// "active_set or ipopt": the names for messages
std::string QpBackendList();
// a new solver of that backend; throws Error listing the names for any other
std::unique_ptr<QpSolver> MakeQpSolver(const std::string& name);

}  // namespace hbal

#endif  // HBAL_QP_QP_BACKENDS_H_
