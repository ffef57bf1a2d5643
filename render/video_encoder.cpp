#include "render/video_encoder.h"

#include <sys/wait.h>

#include <csignal>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <system_error>

namespace testbed::render {
namespace {

// A path as one single-quoted shell word.
std::string ShellQuoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'') {
      out += "'\\''";
    } else {
      out.push_back(c);
    }
  }
  out.push_back('\'');
  return out;
}

}  // namespace

VideoEncoder::VideoEncoder(const std::filesystem::path& path, int width, int height, double fps)
    : path_(path), partial_(path.string() + ".partial"), width_(width), height_(height) {
  if (width <= 0 || height <= 0 || width % 2 || height % 2) {
    throw std::invalid_argument("VideoEncoder: H.264 yuv420p needs an even, positive size (got " +
                                std::to_string(width) + "x" + std::to_string(height) + ")");
  }
  if (!(fps > 0)) throw std::invalid_argument("VideoEncoder: fps must be > 0");
  char rate[32];
  std::snprintf(rate, sizeof rate, "%.6g", fps);
  // -bitexact and one thread: the same frames give the same bytes.
  const std::string cmd =
      "ffmpeg -nostdin -hide_banner -loglevel error -y -f rawvideo -pix_fmt rgb24 -s " +
      std::to_string(width) + "x" + std::to_string(height) + " -r " + rate +
      " -i - -c:v libx264 -preset veryfast -threads 1 -pix_fmt yuv420p -flags +bitexact "
      "-fflags +bitexact -movflags +faststart -f mp4 " + ShellQuoted(partial_.string());
  pipe_ = popen(cmd.c_str(), "w");
  if (!pipe_) throw std::runtime_error("cannot start ffmpeg for '" + path.string() + "'");
  // Unbuffered: every byte is written inside Add's SIGPIPE guard, none is left for pclose.
  std::setvbuf(pipe_, nullptr, _IONBF, 0);
}

namespace {
// pclose with SIGPIPE ignored (a dead ffmpeg must not kill us).
int ClosePipe(std::FILE* pipe) {
  void (*previous)(int) = std::signal(SIGPIPE, SIG_IGN);
  const int status = pclose(pipe);
  std::signal(SIGPIPE, previous);
  return status;
}
}  // namespace

VideoEncoder::~VideoEncoder() {
  if (!pipe_) return;
  ClosePipe(pipe_);
  std::error_code ec;
  std::filesystem::remove(partial_, ec);
}

void VideoEncoder::Add(const Image& frame) {
  if (!pipe_) throw std::logic_error("VideoEncoder::Add: the video is already finished");
  if (frame.width != width_ || frame.height != height_) {
    throw std::invalid_argument("VideoEncoder::Add: frame is " + std::to_string(frame.width) + "x" +
                                std::to_string(frame.height) + ", the video " +
                                std::to_string(width_) + "x" + std::to_string(height_));
  }
  // A dead ffmpeg must not kill us with SIGPIPE; the short write is reported instead.
  void (*previous)(int) = std::signal(SIGPIPE, SIG_IGN);
  const size_t n = std::fwrite(frame.rgb.data(), 1, frame.rgb.size(), pipe_);
  std::signal(SIGPIPE, previous);
  if (n != frame.rgb.size()) {
    throw std::runtime_error("ffmpeg stopped reading frames for '" + path_.string() +
                             "' (is ffmpeg installed? Debian: apt-get install ffmpeg)");
  }
  ++frames_;
}

void VideoEncoder::Finish() {
  if (!pipe_) throw std::logic_error("VideoEncoder::Finish: called twice");
  const int status = ClosePipe(pipe_);
  pipe_ = nullptr;
  std::error_code ec;
  if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::filesystem::remove(partial_, ec);
    const int code = status != -1 && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    throw std::runtime_error("ffmpeg failed writing '" + path_.string() + "' (exit status " +
                             std::to_string(code) + (code == 127 ? ": ffmpeg not found; Debian: apt-get install ffmpeg" : "") +
                             ")");
  }
  std::filesystem::rename(partial_, path_, ec);
  if (ec) throw std::runtime_error("cannot rename '" + partial_.string() + "' to '" + path_.string() + "'");
}

}  // namespace testbed::render
