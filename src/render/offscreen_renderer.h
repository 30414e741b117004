// headless rendering of a mujoco model with osmesa (software opengl, no display needed), in two
// halves: the scene of a state (cpu, any thread) and its pixels (opengl, the renderer's thread).
#ifndef HBAL_RENDER_OFFSCREEN_RENDERER_H_
#define HBAL_RENDER_OFFSCREEN_RENDERER_H_

#include <memory>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "render/image.h"
#include "render/overlay.h"

namespace hbal {

// the geoms, lights and camera of one state with its overlay, in a mujoco scene: what a
// renderer draws. made by SceneBuilder on any thread, then drawn by OffscreenRenderer::Draw;
// used by one thread at a time (mjr_render sorts its geoms)
class FrameScene {
 public:
  explicit FrameScene(const mjModel* m);
  ~FrameScene();
  FrameScene(const FrameScene&) = delete;
  FrameScene& operator=(const FrameScene&) = delete;

  mjvScene* scene() { return &scn_; }
  const std::string& text() const { return text_; }

 private:
  friend class SceneBuilder;
  mjvScene scn_;
  std::string text_;  // drawn over the scene, top left
};

// a side view of the robot for a model with no camera named "side": a tracking camera on the
// first free joint's body (its subtree's com) from the robot's left (−y, looking along +y),
// 10° from above, twice the robot's height away (its collision and visual geoms at qpos0);
// mujoco's free camera for a model without a free joint
mjvCamera SideView(const mjModel* m);

// the cpu half: a camera and mujoco's default visual options for a model. Update reads only
// the model and the state, so it may run beside a renderer drawing another scene
class SceneBuilder {
 public:
  // camera: a named mjcf camera, or "free" (before any mjcf camera of that name) for
  // mujoco's default free camera at the model centre, or "" for the model's camera "side" or,
  // a model without one, a side view made from the model (SideView); throws Error listing the
  // valid names
  SceneBuilder(const mjModel* m, const std::string& camera);

  // d must belong to the model and be after mj_forward (mj_contactForce needs the solver's
  // efc_force for the contact-force lines)
  void Update(const mjData* d, const Overlay& overlay, FrameScene* frame) const;

  const mjModel* model() const { return model_; }
  const mjvCamera& camera() const { return cam_; }

 private:
  const mjModel* model_;
  mjvCamera cam_;
  mjvOption opt_;
};

// owns an osmesa context and a mujoco render context; makes its context current at each Draw,
// so several renderers may live at once on one thread. a renderer belongs to the thread that
// made it (make it on the thread that draws: see render_thread.h).
// the model's <visual><global offwidth offheight> may be smaller than the image: the render
// context is then made from a private copy of the model with both raised to the image size.
// the copy also sets <quality offsamples="0">: no multisampling, 4x the fragment work in
// software for anti-aliased edges (2.5x a frame's cost, docs/speed.md); the edges are the only
// pixels that differ (tests/render/reference_frame_test.cc). and its shadow map is 1024 x 1024
// at most (<quality shadowsize>; robot A's 2048): ~10 % of a frame's cpu, the shadows' edges
// move by a pixel here and there (the same test). and, when all the model's lights are
// directional, a finite plane's grid (its size[2], the lines' spacing) has 40 quads a side at
// most: robot A's floor, 20 m with lines 0.1 m apart, was 200 x 200 quads drawn three times a
// frame (the scene, the shadow map, the shadowed light), ~40 % of a frame's cpu; only its
// specular highlights depend on the grid (17 pixels of 640 x 480 1-2 levels off).
// mujoco errors during set-up reach mju_user_error: install a throwing handler (Robot::Load
// does) to get hbal::Error instead of an exit.
class OffscreenRenderer {
 public:
  OffscreenRenderer(const mjModel* m, int width, int height, const std::string& camera);
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  // the scene of d (SceneBuilder::Update), drawn
  Image Render(const mjData* d, const Overlay& overlay = Overlay());
  // draws a scene of this renderer's model into image, rows top to bottom; image is sized on
  // first use and then reused (no allocation per frame)
  void Draw(FrameScene* frame, Image* image);

  int width() const { return width_; }
  int height() const { return height_; }
  const SceneBuilder& builder() const { return builder_; }
  // names of the cameras the model defines, in id order
  static std::vector<std::string> CameraNames(const mjModel* m);

 private:
  void MakeCurrent();
  void Release();

  SceneBuilder builder_;
  int width_;
  int height_;
  std::vector<unsigned char> os_buffer_;  // osmesa's own rgba buffer
  void* os_context_ = nullptr;            // OSMesaContext, kept opaque for this header
  bool context_made_ = false;
  bool pack_invert_ = false;              // GL_MESA_pack_invert: glReadPixels rows top down
  mjrContext con_;
  std::unique_ptr<FrameScene> own_scene_;  // Render's scene, made on first use
  std::vector<unsigned char> bottom_up_;  // without pack_invert_: rows bottom to top
};

}  // namespace hbal

#endif  // HBAL_RENDER_OFFSCREEN_RENDERER_H_
