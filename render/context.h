// The GL backend behind one small interface: an off-screen framebuffer with a current GL
// context (compatibility profile; gl_paint.h draws with legacy GL) and a way to read it.
// Today's backend is OSMesa (Debian's libosmesa6, llvmpipe): no X, no GPU. Mesa 25.1
// removes OSMesa; an EGL surfaceless backend can implement the same interface.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace dyadsim::render {

struct GlInfo {
  std::string renderer;  // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
  std::string version;   // GL_VERSION
  std::string vendor;    // GL_VENDOR
};

class OffscreenContext {
 public:
  virtual ~OffscreenContext() = default;
  // Makes this context current on the calling thread. OSMesa holds one current context
  // per thread: a context is used from one thread at a time.
  virtual void make_current() = 0;
  virtual int width() const = 0;   // px
  virtual int height() const = 0;  // px
  // Waits for drawing to finish and copies the frame as 8-bit RGB, rows top to bottom
  // (PNG and ffmpeg order): width · height · 3 bytes.
  virtual void read_rgb(std::vector<std::uint8_t>& rgb) = 0;
  // The strings of the current context.
  GlInfo info() const;
};

// An OSMesa context with an RGBA framebuffer of width × height, made current. Unless the
// environment sets them already, it sets LP_NUM_THREADS=0 (llvmpipe rasterizes in the
// calling thread: fastest here, and leaves the other cores to the simulation). Throws
// std::runtime_error if GALLIUM_DRIVER names a driver OSMesa cannot use (anything but
// llvmpipe or softpipe crashes inside Mesa) or if the context cannot be created.
std::unique_ptr<OffscreenContext> make_osmesa_context(int width, int height);

}  // namespace dyadsim::render
