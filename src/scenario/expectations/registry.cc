// the one list of expectations: one line each, in the order they are read from expect: and
// judged (summary.json's expectations keep it). an expectation NAME.cc in this folder defines
// std::unique_ptr<Expectation> MakeNAMEExpectation(); its line here is X(NAME).
#include <memory>
#include <vector>

#include "scenario/expectation.h"

#define HBAL_EXPECTATIONS(X) \
  X(Upright)                 \
  X(CaptureInside)           \
  X(QMax)                    \
  X(FinalQMax)               \
  X(FootTiltMax)             \
  X(TiltedTimeMax)           \
  X(FinalComErrorMax)        \
  X(FinalJointErrorMax)      \
  X(FidelityMax)             \
  X(SwitchesMin)             \
  X(ForwardMin)              \
  X(FinalSupport)            \
  X(QWithin)                 \
  X(ComReached)              \
  X(Recovered)               \
  X(SolverAgreement)         \
  X(FallTimeMin)

namespace hbal {

#define HBAL_DECLARE_EXPECTATION(name) std::unique_ptr<Expectation> Make##name##Expectation();
HBAL_EXPECTATIONS(HBAL_DECLARE_EXPECTATION)

std::vector<ExpectationFactory> BuiltInExpectations() {
#define HBAL_LIST_EXPECTATION(name) &Make##name##Expectation,
  return {HBAL_EXPECTATIONS(HBAL_LIST_EXPECTATION)};
}

}  // namespace hbal
