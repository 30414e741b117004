// what the public api keeps of the pipeline's stages (not installed): the derived model, and
// the stages' errors as the library's.
#ifndef HUMANOID_BALANCE_INTERNAL_H_
#define HUMANOID_BALANCE_INTERNAL_H_

#include <exception>
#include <utility>
#include <vector>

#include <mujoco/mujoco.h>

#include "humanoid_balance/error.h"
#include "model/robot.h"
#include "model/util/error.h"
#include "reduction/reduced_model.h"

namespace humanoid_balance {
namespace internal {

// what tells one robot from another of the same sizes, exactly: its bodies' frames, masses and
// inertias, its geoms' frames and sizes (the soles), and its actuators' gears and gains
inline std::vector<double> ModelFingerprint(const mjModel* m) {
  std::vector<double> print(m->body_mass, m->body_mass + m->nbody);
  print.insert(print.end(), m->body_inertia, m->body_inertia + 3 * m->nbody);
  print.insert(print.end(), m->body_pos, m->body_pos + 3 * m->nbody);
  print.insert(print.end(), m->body_ipos, m->body_ipos + 3 * m->nbody);
  print.insert(print.end(), m->geom_pos, m->geom_pos + 3 * m->ngeom);
  print.insert(print.end(), m->geom_size, m->geom_size + 3 * m->ngeom);
  print.insert(print.end(), m->actuator_gear, m->actuator_gear + 6 * m->nu);
  for (int i = 0; i < m->nu; ++i) print.push_back(m->actuator_gainprm[mjNGAIN * i]);
  return print;
}

struct DerivedModel {
  hbal::ReducedModel model;
  std::vector<double> fingerprint;  // of the model it was derived from
};

// mujoco's globals as the stages need them while a call of the api runs (an error thrown as
// hbal::Error, warnings quiet, no control callback of the caller's stepping the stages' own
// data), the caller's own again after it: error, warning, allocator (hbal's block reuse is
// posix_memalign and free, as mujoco's default) and mjcb_control. one thread at a time
class ScopedMujocoHooks {
 public:
  ScopedMujocoHooks()
      : error_(mju_user_error), warning_(mju_user_warning), malloc_(mju_user_malloc),
        free_(mju_user_free), control_(mjcb_control) {
    hbal::InstallMujocoHooks();
    mjcb_control = nullptr;
  }
  ~ScopedMujocoHooks() {
    mju_user_error = error_;
    mju_user_warning = warning_;
    mju_user_malloc = malloc_;
    mju_user_free = free_;
    mjcb_control = control_;
  }
  ScopedMujocoHooks(const ScopedMujocoHooks&) = delete;
  ScopedMujocoHooks& operator=(const ScopedMujocoHooks&) = delete;

 private:
  void (*error_)(const char*);
  void (*warning_)(const char*);
  void* (*malloc_)(size_t);
  void (*free_)(void*);
  mjfGeneric control_;
};

// f's result, a stage's error rethrown as the library's with the same line
template <typename F>
auto Translated(F&& f) -> decltype(f()) {
  ScopedMujocoHooks hooks;
  try {
    return f();
  } catch (const hbal::Error& e) {
    throw Error(e.what());
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    throw Error(e.what());  // an ipopt or standard library failure, still one line
  }
}

}  // namespace internal
}  // namespace humanoid_balance

#endif  // HUMANOID_BALANCE_INTERNAL_H_
