// An MP4 (H.264, yuv420p) written by streaming raw RGB frames to an ffmpeg process. The
// file appears whole or not at all: ffmpeg writes NAME.partial, renamed by Finish(); its
// messages go to NAME.partial.log, quoted when it fails (a full disk said as such).
#pragma once

#include <filesystem>
#include <memory>

#include "common/subprocess.h"

#include "render/image.h"

namespace testbed::render {

class VideoEncoder {
 public:
  // Starts ffmpeg (no shell). Throws std::invalid_argument for odd sizes (yuv420p needs
  // even ones) or fps <= 0, std::runtime_error when ffmpeg cannot be started.
  VideoEncoder(const std::filesystem::path& path, int width, int height, double fps);
  ~VideoEncoder();  // abandons an unfinished video (the partial file is removed)
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  // Throws std::invalid_argument for a frame of another size, std::runtime_error (with
  // ffmpeg's reason) when ffmpeg stopped reading.
  void Add(const Image& frame);
  // Waits for ffmpeg and moves the file into place. Throws std::runtime_error (with
  // ffmpeg's exit status) when it failed, e.g. because ffmpeg is not installed.
  void Finish();

 private:
  [[noreturn]] void Failed(const std::string& what);
  std::filesystem::path path_, partial_, log_;
  int width_, height_;
  std::unique_ptr<common::Subprocess> ffmpeg_;  // null once finished
  int frames_ = 0;
};

}  // namespace testbed::render
