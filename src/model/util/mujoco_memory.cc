#include "model/util/mujoco_memory.h"

#include <cstdlib>
#include <mutex>
#include <unordered_map>
#include <utility>
#include <vector>

#include <mujoco/mujoco.h>

namespace hbal {
namespace {

// mujoco's own allocator: 64-byte aligned, the size padded to a multiple of 64
constexpr std::size_t kAlignment = 64;

struct BlockPool {
  std::mutex mutex;
  // size of every large block handed out and not yet freed
  std::unordered_map<void*, std::size_t> live;
  // freed large blocks, oldest first
  std::vector<std::pair<std::size_t, void*>> kept;
  std::size_t kept_bytes = 0;
};

// never destroyed: mujoco may free a block from a static destructor
BlockPool& Pool() {
  static BlockPool* pool = new BlockPool;
  return *pool;
}

void* SystemAllocate(std::size_t size) {
  void* block = nullptr;
  const std::size_t padded = (size + kAlignment - 1) / kAlignment * kAlignment;
  if (posix_memalign(&block, kAlignment, padded ? padded : kAlignment) != 0) return nullptr;
  return block;
}

// the newest kept block of this size, or nullptr; the caller holds the lock
void* TakeKept(BlockPool& pool, std::size_t size) {
  for (auto it = pool.kept.rbegin(); it != pool.kept.rend(); ++it) {
    if (it->first != size) continue;
    void* block = it->second;
    pool.kept_bytes -= size;
    pool.kept.erase(std::next(it).base());
    return block;
  }
  return nullptr;
}

void* Allocate(std::size_t size) {
  if (size < kMinKeptBlockBytes) return SystemAllocate(size);
  BlockPool& pool = Pool();
  std::lock_guard<std::mutex> lock(pool.mutex);
  void* block = TakeKept(pool, size);
  if (!block) block = SystemAllocate(size);
  if (block) pool.live.emplace(block, size);
  return block;
}

void Free(void* block) {
  if (!block) return;
  BlockPool& pool = Pool();
  std::vector<void*> released;
  {
    std::lock_guard<std::mutex> lock(pool.mutex);
    const auto it = pool.live.find(block);
    if (it == pool.live.end() || it->second > kMaxKeptBytes) {
      if (it != pool.live.end()) pool.live.erase(it);
      released.push_back(block);
    } else {
      const std::size_t size = it->second;
      pool.live.erase(it);
      pool.kept.emplace_back(size, block);
      pool.kept_bytes += size;
      while (pool.kept_bytes > kMaxKeptBytes) {
        pool.kept_bytes -= pool.kept.front().first;
        released.push_back(pool.kept.front().second);
        pool.kept.erase(pool.kept.begin());
      }
    }
  }
  for (void* b : released) std::free(b);
}

}  // namespace

void InstallMujocoBlockReuse() {
  static std::once_flag once;
  std::call_once(once, [] {
    Pool();
    mju_user_malloc = Allocate;
    mju_user_free = Free;
  });
}

std::size_t MujocoKeptBytes() {
  BlockPool& pool = Pool();
  std::lock_guard<std::mutex> lock(pool.mutex);
  return pool.kept_bytes;
}

}  // namespace hbal
