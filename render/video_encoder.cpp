#include "render/video_encoder.h"

#include <cstdio>
#include <stdexcept>
#include <string>
#include <system_error>

namespace testbed::render {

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
  common::Subprocess::Options o;
  o.argv = {"ffmpeg", "-nostdin", "-hide_banner", "-loglevel", "error", "-y", "-f", "rawvideo",
            "-pix_fmt", "rgb24", "-s", std::to_string(width) + "x" + std::to_string(height), "-r", rate,
            "-i", "-", "-c:v", "libx264", "-preset", "veryfast", "-threads", "1", "-pix_fmt", "yuv420p",
            "-flags", "+bitexact", "-fflags", "+bitexact", "-movflags", "+faststart", "-f", "mp4",
            partial_.string()};
  o.pipe_stdin = true;
  try {
    ffmpeg_ = std::make_unique<common::Subprocess>(o);
  } catch (const common::ProgramNotFound&) {
    throw std::runtime_error("cannot start ffmpeg for '" + path.string() +
                             "': ffmpeg not found; Debian: apt-get install ffmpeg");
  }
}

VideoEncoder::~VideoEncoder() {
  if (!ffmpeg_) return;
  ffmpeg_.reset();  // closes its input and waits
  std::error_code ec;
  std::filesystem::remove(partial_, ec);
}

void VideoEncoder::Add(const Image& frame) {
  if (!ffmpeg_) throw std::logic_error("VideoEncoder::Add: the video is already finished");
  if (frame.width != width_ || frame.height != height_) {
    throw std::invalid_argument("VideoEncoder::Add: frame is " + std::to_string(frame.width) + "x" +
                                std::to_string(frame.height) + ", the video " +
                                std::to_string(width_) + "x" + std::to_string(height_));
  }
  if (!ffmpeg_->Write(frame.rgb.data(), frame.rgb.size())) {
    throw std::runtime_error("ffmpeg stopped reading frames for '" + path_.string() +
                             "' (is ffmpeg installed? Debian: apt-get install ffmpeg)");
  }
  ++frames_;
}

void VideoEncoder::Finish() {
  if (!ffmpeg_) throw std::logic_error("VideoEncoder::Finish: called twice");
  const int code = ffmpeg_->Wait();
  ffmpeg_.reset();
  std::error_code ec;
  if (code != 0) {
    std::filesystem::remove(partial_, ec);
    throw std::runtime_error("ffmpeg failed writing '" + path_.string() + "' (exit status " +
                             std::to_string(code) + ")");
  }
  std::filesystem::rename(partial_, path_, ec);
  if (ec) throw std::runtime_error("cannot rename '" + partial_.string() + "' to '" + path_.string() + "'");
}

}  // namespace testbed::render
