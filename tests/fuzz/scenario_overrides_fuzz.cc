// libFuzzer target: the --set override parser: KEY=VALUE lines, an empty line, a base
// scenario (fuzz_inputs.h).
// built with -DHBAL_FUZZ=ON, run by tools/fuzz.sh; every hbal::Error is an expected outcome.
#include "fuzz/fuzz_target.h"

HBAL_FUZZ_TARGET(RunScenarioOverrides)
