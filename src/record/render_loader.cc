// Finds and opens the rendering module (record/render_module.h) the first time a run renders,
// and the public rendering functions of record/renderer.h and record/key_frames.h as calls into
// it. Without the module (a build without OSMesa, or a module that cannot be opened) every
// function says why in one sentence: FrameRecorder throws InputError, key frames become
// "unavailable" with that reason.
#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <string>
#include <vector>

#include "core/data_paths.h"
#include "core/errors.h"
#include "plant/mujoco/mujoco_guard.h"
#include "record/key_frames.h"
#include "record/render_module.h"
#include "record/renderer.h"
#include "record/result_folder.h"

namespace fb {
namespace render {
namespace {

// A build without rendering: the reason key frames give, and the error asking for frames gives.
const char* const kNotBuilt = "this build has no off-screen rendering (OSMesa)";
const char* const kNotBuiltFrames =
    "/outputs/frames: this forcebench was built without off-screen rendering (OSMesa and lodepng "
    "were not found at build time); install libosmesa6-dev and liblodepng-dev, rebuild, and run "
    "again, or run without --frames/--video";

const Host kHost{&detail::RunGuarded, &WriteFileAtomic};

struct Loaded {
  const Module* module = nullptr;
  std::string why;  // when module is null
};

Loaded Open() {
  Loaded l;
  if (!FB_HAVE_RENDER) {
    l.why = kNotBuilt;
    return l;
  }
  // FORCEBENCH_RENDER_MODULE, or the installation's library folder, or the build folder.
  const std::string path = DataPath(Data::kRenderModule);
  if (path.empty()) {
    l.why = "the rendering module cannot be loaded: " + DataNotFound(Data::kRenderModule);
    return l;
  }
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    l.why = "the rendering module cannot be loaded: " + path + " does not exist";
    return l;
  }
  void* h = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (h == nullptr) {
    const char* e = dlerror();
    l.why = std::string("the rendering module cannot be loaded: ") + (e ? e : path);
    return l;
  }
  const auto entry = reinterpret_cast<ModuleEntry>(dlsym(h, kModuleEntry));
  if (entry == nullptr) {
    l.why = "the rendering module cannot be loaded: " + path + " has no " + kModuleEntry;
    return l;
  }
  l.module = entry(kModuleAbi, BuildIdentity().c_str(), &kHost);
  if (l.module == nullptr)
    l.why = "the rendering module cannot be loaded: " + path +
            " belongs to another forcebench build (this one is " + BuildIdentity() + ")";
  return l;  // the handle stays open for the life of the process
}

const Loaded& Get() {
  static std::once_flag once;
  static Loaded loaded;
  std::call_once(once, [] { loaded = Open(); });
  return loaded;
}

// The module, or an InputError for a run that asked for frames.
const Module& Require() {
  const Loaded& l = Get();
  if (l.module != nullptr) return *l.module;
  if (!FB_HAVE_RENDER) throw InputError(kNotBuiltFrames);
  throw InputError("/outputs/frames: " + l.why +
                   "; name it with FORCEBENCH_RENDER_MODULE, or run without --frames/--video");
}

}  // namespace

const Module* LoadModule(std::string* why) {
  const Loaded& l = Get();
  if (why != nullptr) *why = l.why;
  return l.module;
}

}  // namespace render

bool RenderingAvailable() { return render::LoadModule() != nullptr; }

std::string RenderingUnavailableReason() {
  std::string why;
  render::LoadModule(&why);
  return why;
}

class FrameRecorder::Impl {
 public:
  std::unique_ptr<render::Recorder> r;
};

FrameRecorder::FrameRecorder(const mjModel* m, std::string model_name,
                             const FrameSettings& settings, double period_s, Tick ticks,
                             std::string frames_dir)
    : impl_(std::make_unique<Impl>()) {
  impl_->r = render::Require().MakeRecorder(m, std::move(model_name), settings, period_s, ticks,
                                            std::move(frames_dir));
}
FrameRecorder::~FrameRecorder() = default;
bool FrameRecorder::Due(Tick k) const { return impl_->r->Due(k); }
void FrameRecorder::Capture(const mjData* d, const FrameText& text) { impl_->r->Capture(d, text); }
FrameStats FrameRecorder::Finish() { return impl_->r->Finish(); }
void FrameRecorder::RenderTo(const mjData* d, const FrameText& text,
                             std::vector<unsigned char>* rgb) {
  impl_->r->RenderTo(d, text, rgb);
}
bool FrameRecorder::Project(const mjData* d, const double p_W[3], double* col, double* row) const {
  return impl_->r->Project(d, p_W, col, row);
}

std::vector<unsigned char> EncodePngFast(const unsigned char* rgb, int width, int height) {
  return render::Require().EncodePngFast(rgb, width, height);
}

KeyFrames RenderKeyFrames(const mjModel* m, const std::string& model_name, const FrameSettings& s,
                          const std::vector<KeyFrameSource>& sources, const ForceTrace& trace,
                          const SheetCaption& caption) {
  return render::Require().RenderKeyFrames(m, model_name, s, sources, trace, caption);
}

std::string AssembleVideo(const std::string& frames_dir, double fps,
                          const std::string& video_path) {
  const render::Module* mod = render::LoadModule();
  if (mod == nullptr) return "no video: " + RenderingUnavailableReason();
  return mod->AssembleVideo(frames_dir, fps, video_path);
}

}  // namespace fb
