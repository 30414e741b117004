// mujoco 3's engine plugin humanoid_balance.balance (actuator capability): a model names it in
// <extension>, and mujoco's own tools run the paper's controller on it. at each mjData's
// creation the instance derives its reduced model from the model (config: order, pose,
// contacts); at each step, after the actuators' own forces, it replaces the motors' forces with
// the controller's (and writes ctrl = τ / gain to show them). docs/library.md#plugin
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <mujoco/mjplugin.h>
#include <mujoco/mujoco.h>

#include "humanoid_balance/controller.h"
#include "humanoid_balance/reduced_model.h"

namespace humanoid_balance {
namespace {

const char* const kAttributes[] = {"order", "pose", "contacts"};

// the plugin's own mjData (the derivation's, the controller's) also run its init and compute:
// inside the plugin those do nothing
thread_local int inside = 0;
struct Inside {
  Inside() { ++inside; }
  ~Inside() { --inside; }
};

std::string Config(const mjModel* m, int instance, const char* key, const std::string& fallback) {
  const char* value = mj_getPluginConfig(m, instance, key);
  return value && *value ? value : fallback;
}

std::vector<std::string> Names(const std::string& list) {
  std::vector<std::string> names;
  std::stringstream stream(list);
  for (std::string name; std::getline(stream, name, ',');) {
    if (!name.empty()) names.push_back(name);
  }
  return names;
}

struct Instance {
  ReducedModel model;
  std::unique_ptr<Controller> controller;
  double time = -1;  // of the last control period: a second mj_forward at it reuses its torques
};

int Init(const mjModel* m, mjData* d, int instance) {
  d->plugin_data[instance] = 0;
  if (inside) return 0;
  Inside guard;
  try {
    DeriveRequest request;
    request.order = std::stoi(Config(m, instance, "order", "5"));
    request.pose = Config(m, instance, "pose", "stand");
    request.contacts = Names(Config(m, instance, "contacts", ""));
    auto state = std::make_unique<Instance>();
    state->model = Derive(m, request);
    state->controller = std::make_unique<Controller>(m, state->model);
    d->plugin_data[instance] = reinterpret_cast<uintptr_t>(state.release());
    return 0;
  } catch (const std::exception& e) {
    mju_warning("humanoid_balance.balance: %s", e.what());
    return -1;
  } catch (...) {
    mju_warning("humanoid_balance.balance: the derivation failed");
    return -1;
  }
}

void Destroy(mjData* d, int instance) {
  delete reinterpret_cast<Instance*>(d->plugin_data[instance]);
  d->plugin_data[instance] = 0;
}

void Reset(const mjModel*, mjtNum*, void* data, int) {
  if (auto* state = static_cast<Instance*>(data)) {
    state->controller->Restart();
    state->time = -1;
  }
}

void Compute(const mjModel* m, mjData* d, int instance, int) {
  auto* state = reinterpret_cast<Instance*>(d->plugin_data[instance]);
  if (!state || inside) return;
  Inside guard;
  try {
    // one control period per step: mj_forward again at the same time (a paused viewer, a
    // second call of the caller's) keeps the period's torques
    if (d->time != state->time || state->controller->last_step().tau.size() != m->nu) {
      state->controller->Step(m, d);
      state->time = d->time;
    }
    const Eigen::VectorXd& tau = state->controller->last_step().tau;
    for (int i = 0; i < m->nu; ++i) d->actuator_force[i] = tau[i];
  } catch (const std::exception& e) {
    mju_warning("humanoid_balance.balance: %s", e.what());
  } catch (...) {
    mju_warning("humanoid_balance.balance: a control step failed");
  }
}

}  // namespace
}  // namespace humanoid_balance

mjPLUGIN_LIB_INIT {
  mjpPlugin plugin;
  mjp_defaultPlugin(&plugin);
  plugin.name = "humanoid_balance.balance";
  plugin.capabilityflags |= mjPLUGIN_ACTUATOR;
  plugin.nattribute = 3;
  plugin.attributes = humanoid_balance::kAttributes;
  plugin.nstate = +[](const mjModel*, int) { return 0; };
  plugin.init = humanoid_balance::Init;
  plugin.destroy = humanoid_balance::Destroy;
  plugin.reset = humanoid_balance::Reset;
  plugin.compute = humanoid_balance::Compute;
  mjp_registerPlugin(&plugin);
}
