// wall time of the controller's and the loop's own steps.
#ifndef HBAL_CONTROL_STOPWATCH_H_
#define HBAL_CONTROL_STOPWATCH_H_

#include <chrono>

namespace hbal {

// µs of wall time since start (steady clock)
inline double MicrosecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start)
      .count();
}

}  // namespace hbal

#endif  // HBAL_CONTROL_STOPWATCH_H_
