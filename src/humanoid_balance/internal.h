// what the public api keeps of the pipeline's stages (not installed): the derived model, and
// the stages' errors as the library's.
#ifndef HUMANOID_BALANCE_INTERNAL_H_
#define HUMANOID_BALANCE_INTERNAL_H_

#include <utility>

#include "humanoid_balance/error.h"
#include "model/util/error.h"
#include "reduction/reduced_model.h"

namespace humanoid_balance {
namespace internal {

struct DerivedModel {
  hbal::ReducedModel model;
};

// f's result, a stage's error rethrown as the library's with the same line
template <typename F>
auto Translated(F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const hbal::Error& e) {
    throw Error(e.what());
  }
}

}  // namespace internal
}  // namespace humanoid_balance

#endif  // HUMANOID_BALANCE_INTERNAL_H_
