#include "render/video.h"

#include <unistd.h>

#include <csignal>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <sys/wait.h>

namespace dyadsim::render {

namespace {

// Single-quoted for /bin/sh.
std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

bool executable(const std::filesystem::path& p) {
  std::error_code ec;
  return std::filesystem::is_regular_file(p, ec) && ::access(p.c_str(), X_OK) == 0;
}

// Writing to a pipe whose reader died raises SIGPIPE, which kills the process by default.
// While frames are sent it is ignored, so the failure surfaces as a write error instead.
struct IgnoreSigpipe {
  IgnoreSigpipe() : previous(std::signal(SIGPIPE, SIG_IGN)) {}
  ~IgnoreSigpipe() { std::signal(SIGPIPE, previous); }
  void (*previous)(int);
};

// ffmpeg interrupted (Ctrl-C, kill): this process stops the same way, exit code 128 + signal,
// rather than reporting a failed video as if ffmpeg had merely erred.
void stop_if_interrupted(int status) {
  if (status != -1 && WIFSIGNALED(status) &&
      (WTERMSIG(status) == SIGINT || WTERMSIG(status) == SIGTERM || WTERMSIG(status) == SIGHUP)) {
    std::signal(WTERMSIG(status), SIG_DFL);
    std::raise(WTERMSIG(status));
  }
}

}  // namespace

std::filesystem::path find_program(const std::string& program) {
  if (program.find('/') != std::string::npos) return executable(program) ? std::filesystem::path(program) : std::filesystem::path{};
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path != nullptr ? path : "/usr/bin:/bin");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const std::filesystem::path candidate = std::filesystem::path(dir.empty() ? "." : dir) / program;
    if (executable(candidate)) return candidate;
  }
  return {};
}

VideoEncoder::VideoEncoder(const std::filesystem::path& file, int width, int height, double fps,
                           const std::string& ffmpeg)
    : file_(file), width_(width), height_(height) {
  if (width <= 0 || height <= 0 || width % 2 != 0 || height % 2 != 0)
    throw std::invalid_argument("video: width and height must be even and positive for yuv420p (got " +
                                std::to_string(width) + "x" + std::to_string(height) + ")");
  if (!std::isfinite(fps) || !(fps > 0.0))
    throw std::invalid_argument("video: fps must be finite and > 0 (got " + std::to_string(fps) + ")");
  const std::filesystem::path program = find_program(ffmpeg);
  if (program.empty())
    throw std::runtime_error("video: '" + ffmpeg + "' was not found on PATH; install it (Debian: apt-get install "
                             "ffmpeg) or leave out --video to write PNG frames");
  partial_ = file.parent_path() / (file.stem().string() + ".partial" + file.extension().string());
  std::ostringstream cmd;
  cmd.precision(17);
  cmd << quote(program.string()) << " -hide_banner -loglevel error -nostdin -y -f rawvideo -pix_fmt rgb24 -s "
      << width << 'x' << height << " -r " << fps << " -i - -pix_fmt yuv420p " << quote(partial_.string());
  pipe_ = ::popen(cmd.str().c_str(), "w");
  if (pipe_ == nullptr) throw std::runtime_error("video: cannot start " + program.string());
}

VideoEncoder::~VideoEncoder() {
  if (pipe_ == nullptr) return;
  ::pclose(pipe_);
  std::error_code ec;
  std::filesystem::remove(partial_, ec);
}

void VideoEncoder::write(const Image& frame) {
  if (pipe_ == nullptr) throw std::logic_error("video: write after finish");
  if (frame.width != width_ || frame.height != height_)
    throw std::invalid_argument("video: frame size differs from the video's");
  const IgnoreSigpipe guard;
  if (std::fwrite(frame.rgb.data(), 1, frame.rgb.size(), pipe_) != frame.rgb.size()) {
    const int status = ::pclose(pipe_);
    pipe_ = nullptr;
    std::error_code ec;
    std::filesystem::remove(partial_, ec);
    stop_if_interrupted(status);
    throw std::runtime_error("video: ffmpeg stopped reading frames (see its message above)");
  }
}

void VideoEncoder::finish() {
  if (pipe_ == nullptr) throw std::logic_error("video: finish called twice");
  const IgnoreSigpipe guard;
  const int status = ::pclose(pipe_);
  pipe_ = nullptr;
  if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::error_code ec;
    std::filesystem::remove(partial_, ec);
    stop_if_interrupted(status);
    throw std::runtime_error("video: ffmpeg failed (exit status " +
                             std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ") writing " +
                             file_.string());
  }
  std::filesystem::rename(partial_, file_);
}

}  // namespace dyadsim::render
