// headless rendering of a mujoco model with osmesa (software opengl, no display needed).
#ifndef HBAL_RENDER_OFFSCREEN_RENDERER_H_
#define HBAL_RENDER_OFFSCREEN_RENDERER_H_

#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "render/image.h"
#include "render/overlay.h"

namespace hbal {

// owns an osmesa context, a mujoco scene and a mujoco render context; makes its context
// current at each Render, so several renderers may live at once (not across threads).
// the model's <visual><global offwidth offheight> may be smaller than the image: the render
// context is then made from a private copy of the model with both raised to the image size.
// mujoco errors during set-up reach mju_user_error: install a throwing handler (Robot::Load
// does) to get hbal::Error instead of an exit.
class OffscreenRenderer {
 public:
  // camera: a named mjcf camera, or "free" (before any mjcf camera of that name) for
  // mujoco's default free camera at the model centre; throws Error listing the valid names
  OffscreenRenderer(const mjModel* m, int width, int height, const std::string& camera);
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  // d must belong to the model given to the constructor and be after mj_forward
  // (mj_contactForce needs the solver's efc_force for the contact-force lines)
  Image Render(const mjData* d, const Overlay& overlay = Overlay());

  int width() const { return width_; }
  int height() const { return height_; }
  // names of the cameras the model defines, in id order
  static std::vector<std::string> CameraNames(const mjModel* m);

 private:
  void MakeCurrent();
  void Release();

  const mjModel* model_;
  int width_;
  int height_;
  std::vector<unsigned char> os_buffer_;  // osmesa's own rgba buffer
  void* os_context_ = nullptr;            // OSMesaContext, kept opaque for this header
  bool scene_made_ = false;
  bool context_made_ = false;
  mjvScene scn_;
  mjrContext con_;
  mjvCamera cam_;
  mjvOption opt_;
  std::vector<unsigned char> bottom_up_;  // mjr_readPixels output, rows bottom to top
};

}  // namespace hbal

#endif  // HBAL_RENDER_OFFSCREEN_RENDERER_H_
