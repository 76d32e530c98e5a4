#include "VideoEncoder.h"

#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

namespace hs::app {

std::optional<std::filesystem::path> findFfmpeg() {
  const char* path = std::getenv("PATH");
  if (!path) return std::nullopt;
  std::stringstream dirs(path);
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (dir.empty()) continue;
    const std::filesystem::path candidate = std::filesystem::path(dir) / "ffmpeg";
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return std::nullopt;
}

void encodeVideo(const std::filesystem::path& ffmpeg, const std::filesystem::path& frameDir, float fps,
                 const std::filesystem::path& out) {
  const std::filesystem::path temp = out.parent_path() / ("." + out.filename().string() + ".partial.mp4");
  const std::string rate = std::to_string(fps);
  const std::string input = (frameDir / "frame-%05d.png").string();
  std::vector<std::string> args = {ffmpeg.string(), "-y", "-loglevel", "error", "-framerate", rate, "-i", input,
                                   "-c:v", "libx264", "-pix_fmt", "yuv420p", "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2",
                                   temp.string()};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  const pid_t child = ::fork();
  if (child < 0) throw std::runtime_error(out.string() + ": cannot start ffmpeg");
  if (child == 0) {
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  std::error_code ignored;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::filesystem::remove(temp, ignored);
    throw std::runtime_error(out.string() + ": ffmpeg failed (exit status " +
                             std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")");
  }
  std::error_code renameError;
  std::filesystem::rename(temp, out, renameError);
  if (renameError) {
    std::filesystem::remove(temp, ignored);
    throw std::runtime_error(out.string() + ": cannot write: " + renameError.message());
  }
}

} // namespace hs::app
