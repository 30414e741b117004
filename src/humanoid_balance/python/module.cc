// the python module humanoid_balance (docs/library.md#python): derive, Controller and run over
// the public api, matrices as numpy arrays, the library's Error as humanoid_balance.Error.
#include <string>
#include <vector>

#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "humanoid_balance/humanoid_balance.h"

namespace py = pybind11;
namespace hb = humanoid_balance;

namespace {

// a controller on the model it was derived from, loaded from the model's mjcf file
class PyController {
 public:
  PyController(const std::string& mjcf, const hb::ReducedModel& model,
               const hb::ControllerParameters& parameters)
      : m_(hb::LoadModel(mjcf)), controller_(m_.get(), model, parameters) {}
  Eigen::VectorXd Step(const Eigen::VectorXd& qpos, const Eigen::VectorXd& qvel) {
    return controller_.Torques(qpos, qvel);
  }
  const hb::ControllerStep& last_step() const { return controller_.last_step(); }
  int failed_solves() const { return controller_.failed_solves(); }
  double timestep() const { return m_->opt.timestep; }

 private:
  hb::MjModelPtr m_;
  hb::Controller controller_;
};

// the model with the file it came from, for Controller
struct PyModel {
  std::string mjcf;
  hb::ReducedModel model;
};

hb::ControllerParameters ParametersOf(const py::kwargs& kwargs) {
  hb::ControllerParameters p;
  for (const auto& item : kwargs) {
    const std::string key = py::cast<std::string>(item.first);
    py::handle value = item.second;
    if (key == "controller") {
      p.controller = py::cast<std::string>(value);
    } else if (key == "solver") {
      p.solver = py::cast<std::string>(value);
    } else {
      double* field = key == "q_weight"       ? &p.q_weight
                      : key == "qdot_weight"  ? &p.qdot_weight
                      : key == "r_weight"     ? &p.r_weight
                      : key == "kp"           ? &p.kp
                      : key == "kd"           ? &p.kd
                      : key == "w_u"          ? &p.w_u
                      : key == "w_a"          ? &p.w_a
                      : key == "w_tau"        ? &p.w_tau
                      : key == "w_c"          ? &p.w_c
                      : key == "friction"     ? &p.friction
                      : key == "torque_limit" ? &p.torque_limit
                                              : nullptr;
      if (!field) throw hb::Error("Controller: unknown parameter '" + key + "'");
      *field = py::cast<double>(value);
    }
  }
  return p;
}

}  // namespace

PYBIND11_MODULE(humanoid_balance, module) {
  module.doc() = "humanoid-balance: reduced models of a humanoid's dynamics and their balance "
                 "controller (docs/library.md)";
  py::register_exception<hb::Error>(module, "Error", PyExc_ValueError);

  py::class_<PyModel>(module, "ReducedModel")
      .def_property_readonly("mjcf", [](const PyModel& p) { return p.mjcf; })
      .def_property_readonly("k", [](const PyModel& p) { return p.model.k; })
      .def_property_readonly("nq", [](const PyModel& p) { return p.model.nq; })
      .def_property_readonly("nv", [](const PyModel& p) { return p.model.nv; })
      .def_property_readonly("nu", [](const PyModel& p) { return p.model.nu; })
      .def_property_readonly("contacts", [](const PyModel& p) { return p.model.contacts; })
      .def_property_readonly("constraints", [](const PyModel& p) { return p.model.constraints; })
      .def_property_readonly("independent_constraints",
                             [](const PyModel& p) { return p.model.independent_constraints; })
      .def_property_readonly("rank", [](const PyModel& p) { return p.model.rank; })
      .def_property_readonly("qpos0", [](const PyModel& p) { return p.model.qpos0; })
      .def_property_readonly("tau0", [](const PyModel& p) { return p.model.tau0; })
      .def_property_readonly("Phi", [](const PyModel& p) { return p.model.Phi; })
      .def_property_readonly("singular_values",
                             [](const PyModel& p) { return p.model.singular_values; })
      .def_property_readonly("Sigma", [](const PyModel& p) { return p.model.Sigma; })
      .def_property_readonly("U", [](const PyModel& p) { return p.model.U; })
      .def_property_readonly("G", [](const PyModel& p) { return p.model.G; })
      .def_property_readonly("C", [](const PyModel& p) { return p.model.C; })
      .def_property_readonly("A", [](const PyModel& p) { return p.model.A; })
      .def_property_readonly("B", [](const PyModel& p) { return p.model.B; })
      .def_property_readonly("input_map", [](const PyModel& p) { return p.model.input_map; })
      .def("__repr__", [](const PyModel& p) {
        return "<humanoid_balance.ReducedModel k=" + std::to_string(p.model.k) + " of " +
               p.mjcf + ">";
      });

  module.def(
      "derive",
      [](const std::string& mjcf, const std::string& pose,
         const std::vector<std::string>& contacts, int order) {
        hb::DeriveRequest request;
        request.pose = pose;
        request.contacts = contacts;
        request.order = order;
        return PyModel{mjcf, hb::Derive(mjcf, request)};
      },
      py::arg("mjcf"), py::arg("pose") = "stand", py::arg("contacts") = std::vector<std::string>{},
      py::arg("order") = 5,
      "the k-DOF linear model of an mjcf file at a pose ('stand', a keyframe or 'default'), "
      "standing on the contact bodies (empty: the feet found)");

  py::class_<PyController>(module, "Controller")
      .def(py::init([](const PyModel& model, const py::kwargs& kwargs) {
             return new PyController(model.mjcf, model.model, ParametersOf(kwargs));
           }),
           py::arg("model"),
           "the paper's controller on a derived model; keyword parameters as "
           "ControllerParameters (q_weight, kp, w_c, controller='lqr', solver='active_set', ...)")
      .def("step", &PyController::Step, py::arg("qpos"), py::arg("qvel"),
           "the torques (N·m, nu) for a measured state, one control period on")
      .def_property_readonly("timestep", &PyController::timestep)
      .def_property_readonly("failed_solves", &PyController::failed_solves)
      .def_property_readonly("x_hat", [](const PyController& c) { return c.last_step().x_hat; })
      .def_property_readonly("u_star", [](const PyController& c) { return c.last_step().u_star; })
      .def_property_readonly("solved", [](const PyController& c) { return c.last_step().solved; });

  module.def(
      "run",
      [](const std::string& scenario, const std::vector<std::string>& overrides) {
        const std::string summary = hb::RunScenario(scenario, overrides);
        return py::module_::import("json").attr("loads")(summary);
      },
      py::arg("scenario"), py::arg("overrides") = std::vector<std::string>{},
      "runs a scenario file (overrides as 'key.path=value') and returns its summary.json as a "
      "dict");
}
