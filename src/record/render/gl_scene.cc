// OSMesa + MuJoCo rendering on the simulation thread. OSMesa is a software GL: no display, no
// GPU, so frames render the same way on a CI machine. MuJoCo 2.2.2 loads its GL functions from
// whichever GL library is in the process; with only OSMesa linked (no EGL, no GLX context)
// that is OSMesa, which must be current before mjr_makeContext.
#include <GL/osmesa.h>

#include <cmath>
#include <cstring>

#include "core/errors.h"
#include "plant/mujoco/mujoco_guard.h"
#include "record/render/render_internal.h"

namespace fb::render {
namespace {

// Overlay text stays readable on large frames.
int FontScaleFor(int height_px) {
  if (height_px < 600) return mjFONTSCALE_100;
  if (height_px < 1000) return mjFONTSCALE_150;
  return mjFONTSCALE_200;
}

constexpr int kWindowPx = 16;  // OSMesa's own framebuffer; frames go to MuJoCo's offscreen one

// One OSMesa context per thread, kept for the next scene on that thread: creating a context
// and letting llvmpipe compile its shader variants again is most of what a run's few key
// frames cost. A second scene alive at once on the thread (frames and key frames) makes its
// own. MuJoCo's render context (per model) is made and freed with each scene.
struct ThreadContext {
  OSMesaContext ctx = nullptr;
  bool in_use = false;
  ~ThreadContext() {
    if (ctx) OSMesaDestroyContext(ctx);
  }
};
thread_local ThreadContext t_context;

OSMesaContext AcquireContext(bool* cached) {
  *cached = !t_context.in_use;
  if (*cached && t_context.ctx) {
    t_context.in_use = true;
    return t_context.ctx;
  }
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 8, nullptr);
  if (ctx && *cached) {
    t_context.ctx = ctx;
    t_context.in_use = true;
  }
  return ctx;
}

void ReleaseContext(OSMesaContext ctx, bool cached) {
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  if (cached)
    t_context.in_use = false;
  else
    OSMesaDestroyContext(ctx);
}

}  // namespace

GlScene::GlScene(const mjModel* m, int camera_id, int width_px, int height_px, bool contact_forces)
    : m_(m), width_(width_px), height_(height_px) {
  OSMesaContext ctx = AcquireContext(&cached_);
  if (!ctx) throw InputError("cannot create an OSMesa (software OpenGL) context for rendering");
  osmesa_ = ctx;
  window_buf_.assign(4 * kWindowPx * kWindowPx, 0);
  MakeCurrent();

  // MuJoCo reports failures here (no GL, buffers too large) through mju_error: the guard turns
  // them into an exception on this thread.
  mjv_defaultScene(&scn_);
  mjr_defaultContext(&con_);
  const int fontscale = FontScaleFor(height_px);
  std::string error;
  const bool made = TryMujoco(
      [this, m, fontscale] {
        mjv_makeScene(m, &scn_, 2000);
        mjr_makeContext(m, &con_, fontscale);
      },
      &error);
  if (!made) {
    mjv_freeScene(&scn_);
    ReleaseContext(ctx, cached_);
    throw MujocoError("MuJoCo cannot make its render context on OSMesa: " + error);
  }
  if (con_.offWidth < width_px || con_.offHeight < height_px) {
    const std::string have = std::to_string(con_.offWidth) + " x " + std::to_string(con_.offHeight);
    mjr_freeContext(&con_);
    mjv_freeScene(&scn_);
    ReleaseContext(ctx, cached_);
    throw InputError("the OpenGL off-screen buffer is only " + have + " px");
  }
  CallMujoco("selecting the off-screen buffer", [this] { mjr_setBuffer(mjFB_OFFSCREEN, &con_); });

  // Shadows and reflections take most of llvmpipe's time per frame (bench/render_bench) and add
  // nothing to judging a contact.
  scn_.flags[mjRND_SHADOW] = 0;
  scn_.flags[mjRND_REFLECTION] = 0;
  scn_.flags[mjRND_SKYBOX] = 0;

  mjv_defaultOption(&opt_);
  opt_.flags[mjVIS_CONTACTPOINT] = contact_forces ? 1 : 0;
  opt_.flags[mjVIS_CONTACTFORCE] = contact_forces ? 1 : 0;
  mjv_defaultPerturb(&pert_);
  mjv_defaultCamera(&cam_);
  if (camera_id >= 0) {
    cam_.type = mjCAMERA_FIXED;
    cam_.fixedcamid = camera_id;
  } else {
    mjv_defaultFreeCamera(m, &cam_);
  }
}

GlScene::~GlScene() {
  MakeCurrent();
  mjr_freeContext(&con_);
  mjv_freeScene(&scn_);
  // Unbind first: OSMesa frees the framebuffer it made for the context only when released.
  ReleaseContext(static_cast<OSMesaContext>(osmesa_), cached_);
}

void GlScene::MakeCurrent() {
  // Cheap when already current; needed when several recorders share a thread.
  OSMesaMakeCurrent(static_cast<OSMesaContext>(osmesa_), window_buf_.data(), GL_UNSIGNED_BYTE,
                    kWindowPx, kWindowPx);
}

void GlScene::UpdateScene(const mjData* d) {
  // mjv_updateScene takes a non-const mjData but only reads the state (it borrows and returns
  // the scratch stack): rendering never changes the simulation, which a test checks.
  mjData* dd = const_cast<mjData*>(d);
  CallMujoco("updating the scene",
             [this, dd] { mjv_updateScene(m_, dd, &opt_, &pert_, &cam_, mjCAT_ALL, &scn_); });
}

void GlScene::Render(const mjData* d, const char* labels, const char* values, unsigned char* rgb) {
  MakeCurrent();
  UpdateScene(d);
  const mjrRect viewport = {0, 0, width_, height_};
  CallMujoco("rendering a frame", [this, &viewport, labels, values, rgb] {
    mjr_setBuffer(mjFB_OFFSCREEN, &con_);
    mjr_render(viewport, &scn_, &con_);
    if (labels) mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, labels, values, &con_);
    mjr_readPixels(rgb, nullptr, viewport, &con_);
  });
}

void GlScene::RenderPanel(int width_px, int height_px, const float rgb_bg[3], mjvFigure* fig,
                          const char* labels, const char* values, unsigned char* rgb) {
  MakeCurrent();
  const mjrRect viewport = {0, 0, width_px, height_px};
  CallMujoco("rendering a panel", [this, &viewport, rgb_bg, fig, labels, values, rgb] {
    mjr_setBuffer(mjFB_OFFSCREEN, &con_);
    mjr_rectangle(viewport, rgb_bg[0], rgb_bg[1], rgb_bg[2], 1.0f);
    if (fig) mjr_figure(viewport, fig, &con_);
    if (labels) mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, labels, values, &con_);
    mjr_readPixels(rgb, nullptr, viewport, &con_);
  });
}

bool GlScene::Project(const mjData* d, const double p[3], double* col, double* row) {
  UpdateScene(d);
  // The same view mjr_render sets up: mono camera = average of the two eyes; glFrustum with
  // the camera's vertical extent and a horizontal one from the viewport's aspect ratio.
  mjvGLCamera c = mjv_averageCamera(scn_.camera, scn_.camera + 1);
  double fwd[3], up[3], right[3], v[3];
  for (int i = 0; i < 3; ++i) {
    fwd[i] = c.forward[i];
    up[i] = c.up[i];
    v[i] = p[i] - c.pos[i];
  }
  mju_cross(right, fwd, up);
  const double depth = mju_dot3(v, fwd);
  if (depth <= c.frustum_near) return false;
  const double x = mju_dot3(v, right) * c.frustum_near / depth;
  const double y = mju_dot3(v, up) * c.frustum_near / depth;
  const double half_h = 0.5 * (c.frustum_top - c.frustum_bottom);
  const double half_w = half_h * width_ / height_;
  const double y_mid = 0.5 * (c.frustum_top + c.frustum_bottom);
  *col = (x - c.frustum_center + half_w) / (2.0 * half_w) * width_;
  *row = height_ - (y - y_mid + half_h) / (2.0 * half_h) * height_;
  return true;
}

}  // namespace fb::render
