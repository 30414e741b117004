#include "render/render_thread.h"

#include <stdlib.h>

#include <algorithm>
#include <chrono>
#include <mutex>
#include <utility>

#include "model/util/error.h"

namespace hbal {
namespace {

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// llvmpipe rasterises on threads of its own (LP_NUM_THREADS, default one a core), read when
// mesa makes its screen, which all osmesa contexts share. with renderers on threads of their
// own that only hands each frame to another thread and back: 0 rasterises on the drawing
// thread (the same pixels, ~6 % less cpu for a rendered run: docs/speed.md). set once, before
// any renderer of ours is made, on the caller's thread; a value the user set is kept
void RasteriseOnDrawingThreads() {
  static std::once_flag once;
  std::call_once(once, [] { setenv("LP_NUM_THREADS", "0", /*overwrite=*/0); });
}

}  // namespace

RenderThread::RenderThread(const mjModel* m, int width, int height, const std::string& camera,
                           Sink sink, int threads, int slots)
    : model_(m), builder_(m, camera), sink_(std::move(sink)) {
  if (threads < 1 || slots < threads) {
    throw Error("render thread: " + std::to_string(threads) + " threads and " +
                std::to_string(slots) + " slots (need 1 <= threads <= slots)");
  }
  if (threads > 1) RasteriseOnDrawingThreads();
  for (int i = 0; i < slots; ++i) {
    slots_.push_back(std::make_unique<FrameJob>(m));
    free_.push_back(slots_.back().get());
  }
  // the threads make their renderers while the caller goes on (a run's own set-up, the first
  // scenes): an error of theirs comes from the next Acquire or Finish
  for (int i = 0; i < threads; ++i) {
    threads_.emplace_back(&RenderThread::Run, this, width, height, camera);
  }
}

RenderThread::~RenderThread() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    abandon_ = true;
  }
  changed_.notify_all();
  for (std::thread& thread : threads_) {
    if (thread.joinable()) thread.join();
  }
}

void RenderThread::Fail(std::exception_ptr error) {
  if (!error_) error_ = error;
  abandon_ = true;
  changed_.notify_all();
}

void RenderThread::Run(int width, int height, const std::string& camera) {
  // the opengl context is made, used and freed on this thread only
  std::unique_ptr<OffscreenRenderer> renderer;
  std::exception_ptr error;
  try {
    renderer = std::make_unique<OffscreenRenderer>(model_, width, height, camera);
  } catch (...) {
    error = std::current_exception();
  }
  std::unique_lock<std::mutex> lock(mutex_);
  if (error) Fail(error);
  if (!renderer) return;
  for (;;) {
    changed_.wait(lock, [this] { return abandon_ || stop_ || !queue_.empty(); });
    if (abandon_ || queue_.empty()) break;  // abandoned, or stopped with nothing left to draw
    FrameJob* job = queue_.front();
    queue_.pop_front();
    lock.unlock();
    const auto start = std::chrono::steady_clock::now();
    try {
      renderer->Draw(&job->scene, &job->image);
    } catch (...) {
      error = std::current_exception();
    }
    const double seconds = SecondsSince(start);
    lock.lock();
    busy_seconds_ += seconds;
    if (error) {
      Fail(error);
      break;
    }
    drawn_.push_back(job);
    SinkInOrder(&lock);
  }
  lock.unlock();
  renderer.reset();  // its context is this thread's
}

void RenderThread::SinkInOrder(std::unique_lock<std::mutex>* lock) {
  if (sinking_) return;  // that thread takes this frame too when its turn comes
  sinking_ = true;
  while (!abandon_) {
    const auto next = std::find_if(drawn_.begin(), drawn_.end(),
                                   [this](const FrameJob* job) { return job->sequence == sunk_; });
    if (next == drawn_.end()) break;
    FrameJob* job = *next;
    drawn_.erase(next);
    lock->unlock();
    const auto start = std::chrono::steady_clock::now();
    std::exception_ptr error;
    try {
      sink_(*job);
    } catch (...) {
      error = std::current_exception();
    }
    const double seconds = SecondsSince(start);
    lock->lock();
    busy_seconds_ += seconds;
    free_.push_back(job);
    ++sunk_;
    changed_.notify_all();
    if (error) Fail(error);
  }
  sinking_ = false;
}

FrameJob* RenderThread::Acquire() {
  std::unique_lock<std::mutex> lock(mutex_);
  if (finished_) throw Error("render thread: a frame acquired after Finish");
  changed_.wait(lock, [this] { return error_ || !free_.empty(); });
  if (error_) std::rethrow_exception(error_);
  FrameJob* job = free_.back();
  free_.pop_back();
  job->snapshot.clear();
  job->video_frame = false;
  return job;
}

void RenderThread::Submit(FrameJob* job) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    job->sequence = submitted_++;
    queue_.push_back(job);
  }
  changed_.notify_all();
}

void RenderThread::Finish() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    finished_ = true;
    stop_ = true;
  }
  changed_.notify_all();
  for (std::thread& thread : threads_) {
    if (thread.joinable()) thread.join();
  }
  std::lock_guard<std::mutex> lock(mutex_);
  if (error_) std::rethrow_exception(error_);
  if (sunk_ != submitted_) {
    throw Error("render thread: " + std::to_string(submitted_ - sunk_) + " frames not written");
  }
}

double RenderThread::busy_seconds() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return busy_seconds_;
}

}  // namespace hbal
