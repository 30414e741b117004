// the whole public api (docs/library.md): derive a reduced model, balance with it in your own
// loop, run a scenario.
#ifndef HUMANOID_BALANCE_HUMANOID_BALANCE_H_
#define HUMANOID_BALANCE_HUMANOID_BALANCE_H_

#include "humanoid_balance/controller.h"
#include "humanoid_balance/error.h"
#include "humanoid_balance/reduced_model.h"
#include "humanoid_balance/scenario_run.h"

#endif  // HUMANOID_BALANCE_HUMANOID_BALANCE_H_
