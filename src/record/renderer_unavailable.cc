// FrameRecorder in a build without OSMesa or lodepng (FB_HAVE_RENDER=0): everything links,
// and asking for frames is a clear input error instead of a missing feature discovered late.
#if !FB_HAVE_RENDER

#include "core/errors.h"
#include "record/key_frames.h"
#include "record/renderer.h"

namespace fb {
namespace {

const char* const kWhy =
    "/outputs/frames: this forcebench was built without off-screen rendering (OSMesa and lodepng "
    "were not found at build time); install libosmesa6-dev and liblodepng-dev, rebuild, and run "
    "again, or run without --frames/--video";

}  // namespace

bool RenderingAvailable() { return false; }

class FrameRecorder::Impl {};

FrameRecorder::FrameRecorder(const mjModel*, std::string, const FrameSettings&, double, Tick,
                             std::string) {
  throw InputError(kWhy);
}
FrameRecorder::~FrameRecorder() = default;
bool FrameRecorder::Due(Tick) const { return false; }
void FrameRecorder::Capture(const mjData*, const FrameText&) { throw InputError(kWhy); }
FrameStats FrameRecorder::Finish() { return FrameStats{}; }
void FrameRecorder::RenderTo(const mjData*, const FrameText&, std::vector<unsigned char>*) {
  throw InputError(kWhy);
}
bool FrameRecorder::Project(const mjData*, const double*, double*, double*) const { return false; }

std::vector<unsigned char> EncodePngFast(const unsigned char*, int, int) { throw InputError(kWhy); }

KeyFrames RenderKeyFrames(const mjModel*, const std::string&, const FrameSettings&,
                          const std::vector<KeyFrameSource>&, const ForceTrace&,
                          const SheetCaption&) {
  throw InputError(kWhy);
}

std::string AssembleVideo(const std::string&, double, const std::string&) {
  return "no video: this forcebench was built without off-screen rendering";
}

}  // namespace fb

#endif  // !FB_HAVE_RENDER
