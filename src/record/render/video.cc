// frames/*.png -> video.mp4 with ffmpeg, when ffmpeg is on PATH. ffmpeg runs as a child
// process with no shell (paths are passed as arguments), no stdin and errors only.
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "record/render/render_internal.h"
#include "record/renderer.h"

extern char** environ;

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
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 2, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, ffmpeg.c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) return "no video: cannot start " + ffmpeg + " (" + std::strerror(rc) + ")";
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  std::string err;
  {
    std::ifstream in(log);
    std::stringstream ss;
    ss << in.rdbuf();
    err = Trimmed(ss.str());
  }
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
