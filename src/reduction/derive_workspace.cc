#include "reduction/derive_workspace.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <system_error>
#include <thread>

#include "model/util/error.h"

namespace hbal {

DeriveWorkspace::DeriveWorkspace(Robot& robot, int threads) : robot_(&robot) {
  if (threads < 0) throw Error("derivation: threads = " + std::to_string(threads) + " < 0");
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  data_.push_back(robot.data());
  for (int i = 1; i < threads; ++i) {
    own_.push_back(robot.MakeData());
    data_.push_back(own_.back().get());
  }
}

void ParallelFor(int n, const std::vector<mjData*>& data,
                 const std::function<void(int i, mjData* d)>& work) {
  if (n <= 0) return;
  if (data.empty()) throw Error("derivation: no scratch data to work on");
  std::vector<std::exception_ptr> errors(n);
  std::atomic<int> next{0};
  auto run = [&](mjData* d) {
    for (int i = next++; i < n; i = next++) {
      try {
        work(i, d);
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  };
  const int threads = std::min(static_cast<int>(data.size()), n);
  std::vector<std::thread> helpers;
  for (int t = 1; t < threads; ++t) {
    try {
      helpers.emplace_back(run, data[t]);
    } catch (const std::system_error&) {
      break;  // no more threads to be had: the ones there take the rest
    }
  }
  run(data[0]);
  for (std::thread& helper : helpers) helper.join();
  for (const std::exception_ptr& error : errors) {
    if (error) std::rethrow_exception(error);
  }
}

}  // namespace hbal
