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

// Where the module may be, first match wins: $FORCEBENCH_RENDER_MODULE alone when it is set;
// otherwise beside the executable (the build tree), in the install's library folder relative
// to the executable (a moved install), in this build's tree, in the configured install prefix.
std::vector<std::string> Candidates() {
  if (const char* env = std::getenv("FORCEBENCH_RENDER_MODULE"); env != nullptr && *env != '\0')
    return {env};
  std::vector<std::string> out;
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    out.push_back((exe.parent_path() / kModuleFile).string());
    out.push_back((exe.parent_path().parent_path() / FB_INSTALL_LIBDIR / kModuleFile).string());
  }
#ifdef FB_RENDER_MODULE_BUILD
  out.push_back(FB_RENDER_MODULE_BUILD);
#endif
#ifdef FB_RENDER_MODULE_INSTALL
  out.push_back(FB_RENDER_MODULE_INSTALL);
#endif
  return out;
}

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
  const std::vector<std::string> paths = Candidates();
  const bool chosen = paths.size() == 1;  // by FORCEBENCH_RENDER_MODULE
  std::string tried;
  for (const std::string& path : paths) {
    std::error_code ec;
    if (!chosen && !std::filesystem::exists(path, ec)) {
      tried += (tried.empty() ? "" : ", ") + path;
      continue;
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
  l.why = std::string("the rendering module cannot be loaded: ") + kModuleFile + " is in none of " +
          tried;
  return l;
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
                   "; install it beside the forcebench executable or name it with "
                   "FORCEBENCH_RENDER_MODULE, or run without --frames/--video");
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
