// A video written by piping raw RGB frames to ffmpeg (Debian package `ffmpeg`).
//
//   ffmpeg -f rawvideo -pix_fmt rgb24 -s WxH -r FPS -i - -pix_fmt yuv420p FILE
//
// ffmpeg picks the container and codec from the file's extension (.mp4: H.264 with
// Debian's build). The file is written under a temporary name beside it (NAME.partial.EXT)
// and renamed when ffmpeg succeeds, so a failed run leaves no half-written video.
#pragma once

#include <cstdio>
#include <filesystem>
#include <string>

#include "render/image.h"

namespace dyadsim::render {

// The full path of `program` found on PATH (or `program` itself if it holds a '/' and is
// executable); empty if there is none.
std::filesystem::path find_program(const std::string& program);

class VideoEncoder {
 public:
  // Starts ffmpeg. Throws std::runtime_error if `ffmpeg` is not found (saying how to
  // install it), std::invalid_argument for an odd width or height (yuv420p needs even
  // sizes) or an fps that is not finite and > 0.
  VideoEncoder(const std::filesystem::path& file, int width, int height, double fps,
               const std::string& ffmpeg = "ffmpeg");
  ~VideoEncoder();  // abandons an unfinished video: stops ffmpeg, removes the partial file
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  // Sends one frame (its size must be the video's). Throws std::runtime_error if ffmpeg
  // stopped reading.
  void write(const Image& frame);
  // Waits for ffmpeg to finish and moves the video into place. Throws std::runtime_error
  // if ffmpeg failed.
  void finish();

 private:
  std::filesystem::path file_, partial_;
  int width_, height_;
  std::FILE* pipe_ = nullptr;
};

}  // namespace dyadsim::render
