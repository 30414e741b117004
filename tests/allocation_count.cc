#include "allocation_count.h"

#include <atomic>
#include <cstddef>

// glibc's own allocator, under the names it exports beside malloc
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* pointer, std::size_t size);
}

namespace {
std::atomic<long> allocations{0};
}  // namespace

// the executable's definitions take the place of libc's for every library it loads; free,
// memalign and the rest stay glibc's (they accept what __libc_malloc returns)
extern "C" {
void* malloc(std::size_t size) {
  allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) {
  allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(count, size);
}
void* realloc(void* pointer, std::size_t size) {
  allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(pointer, size);
}
}

namespace hbal {

long AllocationCount() { return allocations.load(std::memory_order_relaxed); }

}  // namespace hbal
