#include "qp/qp_backends.h"

#include <algorithm>
#include <functional>
#include <utility>

#include "model/util/error.h"
#include "qp/active_set_qp_solver.h"
#include "qp/ipopt_qp_solver.h"

namespace hbal {
namespace {

struct QpBackend {
  std::string name;
  std::function<std::unique_ptr<QpSolver>()> make;
};

// the one list: the project's own active-set solver (the default), then Ipopt
const std::vector<QpBackend>& Backends() {
  static const std::vector<QpBackend> backends = {
      {"active_set", [] { return std::make_unique<ActiveSetQpSolver>(); }},
      {"ipopt", [] { return std::make_unique<IpoptQpSolver>(); }},
  };
  return backends;
}

}  // namespace

const std::vector<std::string>& QpBackendNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const QpBackend& b : Backends()) out.push_back(b.name);
    return out;
  }();
  return names;
}

bool IsQpBackend(const std::string& name) {
  const auto& names = QpBackendNames();
  return std::find(names.begin(), names.end(), name) != names.end();
}

std::string QpBackendList() {
  const auto& names = QpBackendNames();
  std::string text;
  for (size_t i = 0; i < names.size(); ++i) {
    text += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
  }
  return text;
}

std::unique_ptr<QpSolver> MakeQpSolver(const std::string& name) {
  for (const QpBackend& b : Backends()) {
    if (b.name == name) return b.make();
  }
  throw Error("unknown solver '" + name + "' (" + QpBackendList() + ")");
}

}  // namespace hbal
