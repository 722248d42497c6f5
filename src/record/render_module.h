// The boundary between forcebench and its rendering module, libforcebench_render.so (the OSMesa
// code of record/render/). OSMesa and the libLLVM it pulls in take tens of megabytes of resident
// memory as soon as they are mapped, so the module is opened (dlopen) only when a run renders:
// frames, a video or key frames. A run without them, such as every sweep task, never maps it.
//
// The module is built from the same tree as the program that opens it; the entry point checks
// the ABI number and the version, so a module of another build is refused, not trusted.
// Internal to record/: the rest of forcebench uses record/renderer.h and record/key_frames.h.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <string>
#include <vector>

#include "core/build_info.h"
#include "core/ticks.h"
#include "record/key_frames.h"
#include "record/renderer.h"

namespace fb::render {

// Raised whenever this boundary changes shape.
constexpr int kModuleAbi = 1;
// The module's one exported symbol and its file name.
constexpr const char* kModuleEntry = "fb_render_module";
constexpr const char* kModuleFile = "libforcebench_render.so";
// What program and module must agree on besides the ABI number: "0.1.0 GNU 12.2.0".
inline std::string BuildIdentity() { return std::string(kVersion) + " " + kCompiler; }

// One FrameRecorder's work inside the module (see FrameRecorder for what each call does).
class Recorder {
 public:
  virtual ~Recorder() = default;
  virtual bool Due(Tick k) const = 0;
  virtual void Capture(const mjData* d, const FrameText& text) = 0;
  virtual FrameStats Finish() = 0;
  virtual void RenderTo(const mjData* d, const FrameText& text,
                        std::vector<unsigned char>* rgb) = 0;
  virtual bool Project(const mjData* d, const double p_W[3], double* col, double* row) const = 0;
};

// What the program lends the module: MuJoCo's error handlers are process-wide and belong to
// the program's guard (plant/mujoco/mujoco_guard.h), and result files are written the
// program's way (record/result_folder.h).
struct Host {
  bool (*run_guarded)(void (*fn)(void*), void* arg, std::string* error);
  void (*write_file_atomic)(const std::string& path, const std::string& content);
};

// The module's functions; they throw InputError and MujocoError as the public ones document.
class Module {
 public:
  virtual ~Module() = default;
  virtual std::unique_ptr<Recorder> MakeRecorder(const mjModel* m, std::string model_name,
                                                 const FrameSettings& settings, double period_s,
                                                 Tick ticks, std::string frames_dir) const = 0;
  virtual KeyFrames RenderKeyFrames(const mjModel* m, const std::string& model_name,
                                    const FrameSettings& s,
                                    const std::vector<KeyFrameSource>& sources,
                                    const ForceTrace& trace, const SheetCaption& caption) const = 0;
  virtual std::vector<unsigned char> EncodePngFast(const unsigned char* rgb, int width,
                                                   int height) const = 0;
  virtual std::string AssembleVideo(const std::string& frames_dir, double fps,
                                    const std::string& video_path) const = 0;
};

// The entry point's type: null when abi or build (BuildIdentity()) is not the module's own (host is
// kept and used for the life of the process).
using ModuleEntry = const Module* (*)(int abi, const char* build, const Host* host);

// The module of this process, opened on the first call (thread-safe; never closed). Null when
// there is none, with *why (when not null) saying why in one sentence: a build without
// rendering, or the file that could not be opened and the loader's message.
const Module* LoadModule(std::string* why = nullptr);

}  // namespace fb::render
