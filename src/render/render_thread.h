// renderers on threads of their own, fed scenes built on the caller's thread: the simulation
// goes on while the previous frames are drawn, written and encoded.
#ifndef HBAL_RENDER_RENDER_THREAD_H_
#define HBAL_RENDER_RENDER_THREAD_H_

#include <condition_variable>
#include <deque>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <mujoco/mujoco.h>

#include "render/image.h"
#include "render/offscreen_renderer.h"

namespace hbal {

// one frame in flight: its scene (filled by the caller), its pixels (filled by the thread) and
// what the sink is to do with them. slots are reused: nothing is allocated per frame
struct FrameJob {
  explicit FrameJob(const mjModel* m) : scene(m) {}
  FrameScene scene;
  Image image;
  std::string snapshot;      // png path, or empty
  bool video_frame = false;  // a frame of the video
  long sequence = 0;         // submission order (set by Submit)
};

// each thread has an opengl context of its own (made, used and freed there) and draws whichever
// frame is next; the sink gets the drawn frames one at a time in submission order, on one of the
// threads. the caller builds each frame's scene with builder() into a slot from Acquire, then
// Submits it. an unknown camera is thrown by the constructor; the threads make their renderers
// while the caller goes on, and an error of that set-up, of the sink or of a draw stops the
// threads and is thrown by the next Acquire or Finish. a frame is a function of its scene only:
// the pictures do not depend on the number of threads (tests/render/render_thread_test.cc). two
// threads draw two frames at once: llvmpipe's own threads share only the rasterisation of a
// frame, and as much again is serial (docs/speed.md); with more than one thread llvmpipe
// rasterises on the drawing threads (LP_NUM_THREADS=0 unless set: render_thread.cc)
class RenderThread {
 public:
  using Sink = std::function<void(const FrameJob& job)>;

  // threads: renderers (opengl contexts); slots: frames in flight at most (the caller waits in
  // Acquire when all are), at least threads
  RenderThread(const mjModel* m, int width, int height, const std::string& camera, Sink sink,
               int threads = 2, int slots = 4);
  // stops the threads without drawing the frames still queued
  ~RenderThread();
  RenderThread(const RenderThread&) = delete;
  RenderThread& operator=(const RenderThread&) = delete;

  const SceneBuilder& builder() const { return builder_; }
  // a free slot, its scene to be filled by the caller; waits while every slot is in flight
  FrameJob* Acquire();
  // queues an acquired slot to be drawn
  void Submit(FrameJob* job);
  // waits until every submitted frame is drawn and sunk, then ends the threads; throws their
  // error if any. nothing may be acquired after
  void Finish();
  // the threads' seconds drawing and sinking, summed (after Finish: all of them)
  double busy_seconds() const;

 private:
  void Run(int width, int height, const std::string& camera);
  // sinks the drawn frames that are next in order, unless another thread is at it (locked)
  void SinkInOrder(std::unique_lock<std::mutex>* lock);
  void Fail(std::exception_ptr error);  // locked

  const mjModel* model_;
  SceneBuilder builder_;
  Sink sink_;
  std::vector<std::unique_ptr<FrameJob>> slots_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<FrameJob*> free_;
  std::deque<FrameJob*> queue_;  // to draw, in order
  std::vector<FrameJob*> drawn_;  // drawn, not yet sunk, any order
  long submitted_ = 0, sunk_ = 0;
  bool sinking_ = false;  // a thread is in the sink
  bool stop_ = false;     // no more frames: end when all are sunk
  bool abandon_ = false;  // end now
  bool finished_ = false;
  std::exception_ptr error_;
  double busy_seconds_ = 0;
  std::vector<std::thread> threads_;
};

}  // namespace hbal

#endif  // HBAL_RENDER_RENDER_THREAD_H_
