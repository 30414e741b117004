// libFuzzer target: the scenario loader (LoadScenario): the input is a scenario file.
// built with -DHBAL_FUZZ=ON, run by tools/fuzz.sh; every hbal::Error is an expected outcome.
#include "fuzz/fuzz_target.h"

HBAL_FUZZ_TARGET(RunScenarioLoader)
