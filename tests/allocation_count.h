// heap allocations counted in the binary that links allocation_count.cc (the benchmarks, and
// tests/control/balance_controller_test.cc): issue 21, no heap allocation in the tick.
#ifndef HBAL_TESTS_ALLOCATION_COUNT_H_
#define HBAL_TESTS_ALLOCATION_COUNT_H_

namespace hbal {

// calls of malloc, calloc and realloc so far in this process, on every thread: eigen's, mujoco's
// and operator new's allocations all pass through them (allocation_count.cc replaces them with
// counting wrappers around glibc's own)
long AllocationCount();

}  // namespace hbal

#endif  // HBAL_TESTS_ALLOCATION_COUNT_H_
