// what the public api keeps of the pipeline's stages (not installed): the derived model, and
// the stages' errors as the library's.
#ifndef HUMANOID_BALANCE_INTERNAL_H_
#define HUMANOID_BALANCE_INTERNAL_H_

#include <utility>

#include "humanoid_balance/error.h"
#include "model/robot.h"
#include "model/util/error.h"
#include "reduction/reduced_model.h"

namespace humanoid_balance {
namespace internal {

struct DerivedModel {
  hbal::ReducedModel model;
};

// mujoco's error and warning handlers as the stages need them (an error thrown as hbal::Error,
// warnings quiet) while a call of the api runs, the caller's own again after it
class ScopedMujocoHooks {
 public:
  ScopedMujocoHooks() : error_(mju_user_error), warning_(mju_user_warning) {
    hbal::InstallMujocoHooks();
  }
  ~ScopedMujocoHooks() {
    mju_user_error = error_;
    mju_user_warning = warning_;
  }
  ScopedMujocoHooks(const ScopedMujocoHooks&) = delete;
  ScopedMujocoHooks& operator=(const ScopedMujocoHooks&) = delete;

 private:
  void (*error_)(const char*);
  void (*warning_)(const char*);
};

// f's result, a stage's error rethrown as the library's with the same line
template <typename F>
auto Translated(F&& f) -> decltype(f()) {
  ScopedMujocoHooks hooks;
  try {
    return f();
  } catch (const hbal::Error& e) {
    throw Error(e.what());
  }
}

}  // namespace internal
}  // namespace humanoid_balance

#endif  // HUMANOID_BALANCE_INTERNAL_H_
