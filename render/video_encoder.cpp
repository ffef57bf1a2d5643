#include "render/video_encoder.h"

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>
#include <system_error>

namespace testbed::render {

VideoEncoder::VideoEncoder(const std::filesystem::path& path, int width, int height, double fps)
    : path_(path), partial_(path.string() + ".partial"), log_(path.string() + ".partial.log"),
      width_(width), height_(height) {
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
  o.stderr_file = log_;
  try {
    ffmpeg_ = std::make_unique<common::Subprocess>(o);
  } catch (const common::ProgramNotFound&) {
    throw std::runtime_error("cannot start ffmpeg for '" + path.string() +
                             "': ffmpeg not found; Debian: apt-get install ffmpeg");
  }
}

VideoEncoder::~VideoEncoder() {
  std::error_code ec;
  if (ffmpeg_) {
    ffmpeg_.reset();  // closes its input and waits
    std::filesystem::remove(partial_, ec);
  }
  std::filesystem::remove(log_, ec);
}

namespace {

// ffmpeg's last message, and a plain word for the failures a user can fix.
std::string Reason(const std::filesystem::path& log) {
  std::ifstream in(log);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  if (last.find("No space left on device") != std::string::npos) return "the disk is full: " + last;
  if (last.find("File too large") != std::string::npos) return "the file size limit was reached: " + last;
  return last.empty() ? "ffmpeg said nothing" : "ffmpeg: " + last;
}

// Whether the MP4's top-level boxes (size, type) tile the file exactly and include the
// movie header and the media data. ffmpeg can exit 0 after a write failed (a file-size
// limit cut the file): this is what tells.
bool Mp4Complete(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return false;
  const auto size = static_cast<std::uint64_t>(in.tellg());
  std::uint64_t at = 0;
  bool moov = false, mdat = false;
  while (at < size) {
    unsigned char h[16];
    in.seekg(static_cast<std::streamoff>(at));
    if (size - at < 8 || !in.read(reinterpret_cast<char*>(h), 8)) return false;
    std::uint64_t box = (std::uint64_t{h[0]} << 24) | (std::uint64_t{h[1]} << 16) | (std::uint64_t{h[2]} << 8) | h[3];
    const std::string type(reinterpret_cast<const char*>(h + 4), 4);
    if (box == 1) {  // a 64-bit size follows
      if (size - at < 16 || !in.read(reinterpret_cast<char*>(h + 8), 8)) return false;
      box = 0;
      for (int i = 8; i < 16; ++i) box = (box << 8) | h[i];
    } else if (box == 0) {
      box = size - at;  // to the end of the file
    }
    if (box < 8 || box > size - at) return false;
    moov |= type == "moov";
    mdat |= type == "mdat";
    at += box;
  }
  return moov && mdat;
}

}  // namespace

void VideoEncoder::Failed(const std::string& what) {
  const int code = ffmpeg_ ? ffmpeg_->Wait() : -1;
  ffmpeg_.reset();
  std::error_code ec;
  std::filesystem::remove(partial_, ec);
  throw std::runtime_error("cannot write the video '" + path_.string() + "': " + what + " (exit status " +
                           std::to_string(code) + "; " + Reason(log_) + ")");
}

void VideoEncoder::Add(const Image& frame) {
  if (!ffmpeg_) throw std::logic_error("VideoEncoder::Add: the video is already finished");
  if (frame.width != width_ || frame.height != height_) {
    throw std::invalid_argument("VideoEncoder::Add: frame is " + std::to_string(frame.width) + "x" +
                                std::to_string(frame.height) + ", the video " +
                                std::to_string(width_) + "x" + std::to_string(height_));
  }
  if (!ffmpeg_->Write(frame.rgb.data(), frame.rgb.size())) Failed("ffmpeg stopped reading frames");
  ++frames_;
}

void VideoEncoder::Finish() {
  if (!ffmpeg_) throw std::logic_error("VideoEncoder::Finish: called twice");
  const int code = ffmpeg_->Wait();
  if (code != 0) Failed("ffmpeg failed");
  if (!Mp4Complete(partial_)) Failed("ffmpeg exited 0 but the file is cut short (is the disk full?)");
  ffmpeg_.reset();
  std::error_code ec;
  std::filesystem::remove(log_, ec);
  std::filesystem::rename(partial_, path_, ec);
  if (ec) throw std::runtime_error("cannot rename '" + partial_.string() + "' to '" + path_.string() + "'");
}

}  // namespace testbed::render
