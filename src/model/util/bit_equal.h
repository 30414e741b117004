// whether two dense matrices (or vectors, or maps of them) of doubles are the same to the bit:
// the test of the caches that keep what was computed from a matrix (Sᵀ's factors, the QP's
// rows, B̃). one pass of memcmp, where == compares entry by entry; a ±0 that differs in its sign
// alone counts as a change (the cache is made again: never a wrong hit).
#ifndef HBAL_MODEL_UTIL_BIT_EQUAL_H_
#define HBAL_MODEL_UTIL_BIT_EQUAL_H_

#include <cstring>

namespace hbal {

// a and b contiguous, column-major or of one layout
template <typename A, typename B>
bool BitEqual(const A& a, const B& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * a.size()) == 0;
}

}  // namespace hbal

#endif  // HBAL_MODEL_UTIL_BIT_EQUAL_H_
