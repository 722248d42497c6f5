// frames/*.png -> video.mp4 with ffmpeg, when ffmpeg is on PATH. ffmpeg runs as a child
// process with no shell (paths are passed as arguments), no stdin and errors only.
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "core/file_text.h"
#include "core/spawn.h"
#include "record/render/render_internal.h"
#include "record/renderer.h"

namespace fb {
namespace {

std::string FindOnPath(const std::string& exe) {
  const char* path = std::getenv("PATH");
  std::stringstream ss(path ? path : "");
  std::string dir;
  while (std::getline(ss, dir, ':')) {
    if (dir.empty()) continue;
    const std::string full = dir + "/" + exe;
    if (access(full.c_str(), X_OK) == 0) return full;
  }
  return "";
}

std::string Trimmed(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  if (s.size() > 300) s = s.substr(0, 297) + "...";
  return s;
}

}  // namespace

std::string render::AssembleVideoFfmpeg(const std::string& frames_dir, double fps,
                                        const std::string& video_path) {
  const std::string ffmpeg = FindOnPath("ffmpeg");
  if (ffmpeg.empty())
    return "no video: ffmpeg was not found on PATH (install ffmpeg for video.mp4); the frames "
           "are in " +
           frames_dir + "/";
  const std::string tmp = video_path + ".tmp";
  const std::string log = video_path + ".ffmpeg.log";
  char rate[32];
  std::snprintf(rate, sizeof(rate), "%.6g", fps);
  // H.264 needs even sizes and yuv420p for players to show it; the pad keeps odd frame sizes.
  std::vector<std::string> args = {ffmpeg,
                                   "-y",
                                   "-nostdin",
                                   "-loglevel",
                                   "error",
                                   "-framerate",
                                   rate,
                                   "-i",
                                   frames_dir + "/frame_%06d.png",
                                   "-c:v",
                                   "libx264",
                                   "-preset",
                                   "veryfast",
                                   "-pix_fmt",
                                   "yuv420p",
                                   "-vf",
                                   "pad=ceil(iw/2)*2:ceil(ih/2)*2",
                                   "-f",
                                   "mp4",
                                   tmp};
  const ChildResult child = SpawnAndWait(ffmpeg, args, log);
  if (child.spawn_error != 0)
    return "no video: cannot run " + ffmpeg + " (" + std::strerror(child.spawn_error) + ")";
  const int status = child.status;
  const std::string err = Trimmed(FileText(log));
  std::error_code ec;
  std::filesystem::remove(log, ec);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::filesystem::remove(tmp, ec);
    return "no video: ffmpeg failed (exit " +
           std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")" +
           (err.empty() ? "" : ": " + err) + "; the frames are in " + frames_dir + "/";
  }
  if (std::rename(tmp.c_str(), video_path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::filesystem::remove(tmp, ec);
    return "no video: cannot rename " + tmp + " into place (" + why + ")";
  }
  return "";
}

}  // namespace fb
