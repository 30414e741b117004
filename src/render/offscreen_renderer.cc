#include "render/offscreen_renderer.h"

#include <algorithm>
#include <cstring>
#include <limits>
#include <memory>
#include <string>

#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include "model/mujoco_compat.h"
#include "model/util/error.h"
#include "model/util/names.h"
#include "render/scene_decor.h"

namespace hbal {
namespace {

constexpr int kMaxGeom = 2000;  // model geoms + decor + contact lines
// the shadow map's side at most (the header: 2048 -> 1024)
constexpr int kMaxShadowSize = 1024;
// a finite plane's grid of quads, at most this many a side (the header)
constexpr double kMaxPlaneQuads = 40;

OSMesaContext Os(void* context) { return static_cast<OSMesaContext>(context); }

// whether every light of m is directional (the headlight is)
bool OnlyDirectionalLights(const mjModel* m) {
  for (int i = 0; i < m->nlight; ++i) {
    if (!mjcompat::LightDirectional(m, i)) return false;
  }
  return true;
}

// a finite plane is drawn as a grid of quads, its lines geom_size[2] apart (at most
// mjMAXPLANEGRID a side); lit by directional lights only its specular highlights depend on the
// grid: coarser lines, kMaxPlaneQuads a side at most
void CoarsenPlaneGrids(mjModel* m) {
  if (!OnlyDirectionalLights(m)) return;  // a spot or point light's pool needs the grid
  for (int i = 0; i < m->ngeom; ++i) {
    mjtNum* size = m->geom_size + 3 * i;
    if (m->geom_type[i] != mjGEOM_PLANE || size[0] <= 0 || size[1] <= 0) continue;
    size[2] = std::max(size[2], 2 * std::max(size[0], size[1]) / kMaxPlaneQuads);
  }
}

}  // namespace

std::vector<std::string> OffscreenRenderer::CameraNames(const mjModel* m) {
  std::vector<std::string> names;
  for (int i = 0; i < m->ncam; ++i) {
    const char* name = mj_id2name(m, mjOBJ_CAMERA, i);
    names.push_back(name ? name : "camera " + std::to_string(i));
  }
  return names;
}

FrameScene::FrameScene(const mjModel* m) {
  mjv_defaultScene(&scn_);
  mjv_makeScene(m, &scn_, kMaxGeom);
}

FrameScene::~FrameScene() { mjv_freeScene(&scn_); }

mjvCamera SideView(const mjModel* m) {
  mjvCamera cam;
  mjv_defaultCamera(&cam);
  int base = -1;
  for (int j = 0; j < m->njnt && base < 0; ++j) {
    if (m->jnt_type[j] == mjJNT_FREE) base = m->jnt_bodyid[j];
  }
  if (base < 0) {
    mjv_defaultFreeCamera(m, &cam);
    return cam;
  }
  // the height of the base's subtree at qpos0
  std::unique_ptr<mjData, void (*)(mjData*)> d(mj_makeData(m), mj_deleteData);
  if (!d) throw Error("renderer: mujoco could not allocate mjData");
  mj_kinematics(m, d.get());
  double low = std::numeric_limits<double>::infinity(), high = -low;
  for (int g = 0; g < m->ngeom; ++g) {
    int b = m->geom_bodyid[g];
    while (b > 0 && b != base) b = m->body_parentid[b];
    if (b != base || m->geom_type[g] == mjGEOM_PLANE) continue;
    low = std::min(low, d->geom_xpos[3 * g + 2] - m->geom_rbound[g]);
    high = std::max(high, d->geom_xpos[3 * g + 2] + m->geom_rbound[g]);
  }
  const double height = high > low ? high - low : m->stat.extent;
  cam.type = mjCAMERA_TRACKING;
  cam.trackbodyid = base;
  cam.azimuth = 90;
  cam.elevation = -10;
  cam.distance = 2 * height;
  return cam;
}

SceneBuilder::SceneBuilder(const mjModel* m, const std::string& camera) : model_(m) {
  mjv_defaultCamera(&cam_);
  const bool side = camera.empty() && mj_name2id(m, mjOBJ_CAMERA, "side") >= 0;
  if (camera.empty() && !side) {
    cam_ = SideView(m);
  } else if (camera == "free") {
    mjv_defaultFreeCamera(m, &cam_);
  } else {
    const int id = mj_name2id(m, mjOBJ_CAMERA, side ? "side" : camera.c_str());
    if (id < 0) {
      std::vector<std::string> valid = OffscreenRenderer::CameraNames(m);
      valid.push_back("free");
      throw Error("unknown camera '" + camera + "'; cameras: " + JoinNames(valid));
    }
    cam_.type = mjCAMERA_FIXED;
    cam_.fixedcamid = id;
  }
  mjv_defaultOption(&opt_);
}

void SceneBuilder::Update(const mjData* d, const Overlay& overlay, FrameScene* frame) const {
  mjvScene* scn = frame->scene();
  // mujoco 2.2 takes a non-const mjData, option and camera here but only reads the first two;
  // the camera is copied so that builders stay const (a free camera is updated in place)
  mjvCamera cam = cam_;
  // a tracking camera looks at its body's subtree com (mujoco 2.2 moves its lookat a fifth of
  // the way there per update, mujoco 3 all of it: from there both are the com)
  if (cam.type == mjCAMERA_TRACKING) mju_copy3(cam.lookat, d->subtree_com + 3 * cam.trackbodyid);
  mjvOption opt = opt_;
  mjv_updateScene(model_, const_cast<mjData*>(d), &opt, nullptr, &cam, mjCAT_ALL, scn);
  for (const Arrow& push : overlay.pushes) AddArrow(push, scn);
  if (overlay.contact_forces) AddContactForces(model_, d, overlay.force_scale, scn);
  frame->text_ = overlay.text;
}

OffscreenRenderer::OffscreenRenderer(const mjModel* m, int width, int height,
                                     const std::string& camera)
    : builder_(m, camera), width_(width), height_(height) {
  if (width <= 0 || height <= 0) {
    throw Error("renderer: image size " + std::to_string(width) + "x" + std::to_string(height) +
                " is not positive");
  }
  mjr_defaultContext(&con_);
  os_context_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!os_context_) throw Error("renderer: OSMesaCreateContextExt failed");
  os_buffer_.resize(4 * static_cast<std::size_t>(width) * height);
  try {
    MakeCurrent();
    // the render context from a copy: the offscreen buffer raised to the image size when the
    // model's is smaller, single-sampled, with a shadow map of 1024 at most and coarser plane
    // grids (see the header)
    std::unique_ptr<mjModel, void (*)(mjModel*)> copy(mj_copyModel(nullptr, m), mj_deleteModel);
    copy->vis.global.offwidth = std::max(width, m->vis.global.offwidth);
    copy->vis.global.offheight = std::max(height, m->vis.global.offheight);
    copy->vis.quality.offsamples = 0;
    copy->vis.quality.shadowsize = std::min(m->vis.quality.shadowsize, kMaxShadowSize);
    CoarsenPlaneGrids(copy.get());
    mjr_makeContext(copy.get(), &con_, mjFONTSCALE_150);
    context_made_ = true;
    mjr_setBuffer(mjFB_OFFSCREEN, &con_);
    if (con_.currentBuffer != mjFB_OFFSCREEN) {
      throw Error("renderer: the offscreen framebuffer is not supported by this opengl");
    }
    const mjrRect max = mjr_maxViewport(&con_);
    if (max.width < width || max.height < height) {
      throw Error("renderer: offscreen buffer " + std::to_string(max.width) + "x" +
                  std::to_string(max.height) + " is smaller than " + std::to_string(width) + "x" +
                  std::to_string(height));
    }
    // mesa reads the rows top down straight into the image when asked; else a flip
    const char* extensions = reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS));
    pack_invert_ = extensions && std::strstr(extensions, "GL_MESA_pack_invert");
    if (pack_invert_) glPixelStorei(GL_PACK_INVERT_MESA, GL_TRUE);
  } catch (...) {
    Release();
    throw;
  }
  if (!pack_invert_) bottom_up_.resize(3 * static_cast<std::size_t>(width) * height);
}

OffscreenRenderer::~OffscreenRenderer() { Release(); }

void OffscreenRenderer::MakeCurrent() {
  if (!OSMesaMakeCurrent(Os(os_context_), os_buffer_.data(), GL_UNSIGNED_BYTE, width_, height_)) {
    throw Error("renderer: OSMesaMakeCurrent failed");
  }
}

void OffscreenRenderer::Release() {
  // mjr_freeContext deletes gl objects of the current context: make it ours (no throw here)
  if (context_made_ &&
      OSMesaMakeCurrent(Os(os_context_), os_buffer_.data(), GL_UNSIGNED_BYTE, width_, height_)) {
    mjr_freeContext(&con_);
  }
  if (os_context_) OSMesaDestroyContext(Os(os_context_));
  context_made_ = false;
  os_context_ = nullptr;
}

Image OffscreenRenderer::Render(const mjData* d, const Overlay& overlay) {
  if (!own_scene_) own_scene_ = std::make_unique<FrameScene>(builder_.model());
  builder_.Update(d, overlay, own_scene_.get());
  Image image;
  Draw(own_scene_.get(), &image);
  return image;
}

void OffscreenRenderer::Draw(FrameScene* frame, Image* image) {
  MakeCurrent();
  mjr_setBuffer(mjFB_OFFSCREEN, &con_);
  const mjrRect viewport = {0, 0, width_, height_};
  mjr_render(viewport, frame->scene(), &con_);
  if (!frame->text().empty()) {
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, frame->text().c_str(), nullptr, &con_);
  }
  image->width = width_;
  image->height = height_;
  image->rgb.resize(3 * static_cast<std::size_t>(width_) * height_);
  if (pack_invert_) {
    mjr_readPixels(image->rgb.data(), nullptr, viewport, &con_);
    return;
  }
  mjr_readPixels(bottom_up_.data(), nullptr, viewport, &con_);
  const std::size_t row = 3 * static_cast<std::size_t>(width_);
  for (int y = 0; y < height_; ++y) {
    std::memcpy(&image->rgb[y * row], &bottom_up_[(height_ - 1 - y) * row], row);
  }
}

}  // namespace hbal
