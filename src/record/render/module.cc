// The rendering module's entry point (record/render_module.h) and the program's services it
// calls through the Host table: the MuJoCo error guard and atomic file writes are the
// program's, never a second copy inside the module.
#include <string>

#include "plant/mujoco/mujoco_guard.h"
#include "record/render/render_internal.h"
#include "record/render_module.h"
#include "record/result_folder.h"

namespace fb {
namespace {

const render::Host* g_host = nullptr;

class OsmesaModule final : public render::Module {
 public:
  std::unique_ptr<render::Recorder> MakeRecorder(const mjModel* m, std::string model_name,
                                                 const FrameSettings& settings, double period_s,
                                                 Tick ticks,
                                                 std::string frames_dir) const override {
    return render::MakeOsmesaRecorder(m, std::move(model_name), settings, period_s, ticks,
                                      std::move(frames_dir));
  }
  KeyFrames RenderKeyFrames(const mjModel* m, const std::string& model_name, const FrameSettings& s,
                            const std::vector<KeyFrameSource>& sources, const ForceTrace& trace,
                            const SheetCaption& caption) const override {
    return render::RenderKeyFramesGl(m, model_name, s, sources, trace, caption);
  }
  std::vector<unsigned char> EncodePngFast(const unsigned char* rgb, int width,
                                           int height) const override {
    return render::EncodePng(rgb, width, height);
  }
  std::string AssembleVideo(const std::string& frames_dir, double fps,
                            const std::string& video_path) const override {
    return render::AssembleVideoFfmpeg(frames_dir, fps, video_path);
  }
};

}  // namespace

// The program's guard and writer, as the module's code calls them.
bool detail::RunGuarded(void (*fn)(void*), void* arg, std::string* error) {
  return g_host->run_guarded(fn, arg, error);
}
void WriteFileAtomic(const std::string& path, const std::string& content) {
  g_host->write_file_atomic(path, content);
}

}  // namespace fb

extern "C" __attribute__((visibility("default"))) const fb::render::Module* fb_render_module(
    int abi, const char* build, const fb::render::Host* host) {
  static const fb::OsmesaModule module;
  if (abi != fb::render::kModuleAbi || build == nullptr || build != fb::render::BuildIdentity() ||
      host == nullptr)
    return nullptr;
  fb::g_host = host;
  return &module;
}
