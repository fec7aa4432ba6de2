// The OSMesa backend of OffscreenContext. OSMesa draws straight into a buffer we own;
// OSMesaPixelStore(OSMESA_Y_UP, 0) makes its first row the top of the image, so a frame
// is read by dropping the alpha bytes, after glFinish (llvmpipe draws asynchronously).
#include <GL/osmesa.h>

#include <GL/gl.h>

#include <cstdlib>
#include <stdexcept>
#include <string>
#include <string_view>

#include "render/context.h"

namespace dyadsim::render {

namespace {

class OsmesaBackend final : public OffscreenContext {
 public:
  OsmesaBackend(int width, int height) : width_(width), height_(height) {
    if (width <= 0 || height <= 0)
      throw std::invalid_argument("OSMesa context: size must be positive (got " + std::to_string(width) +
                                  "x" + std::to_string(height) + ")");
    if (const char* driver = std::getenv("GALLIUM_DRIVER")) {
      const std::string_view d(driver);
      if (d != "llvmpipe" && d != "softpipe")
        throw std::runtime_error("GALLIUM_DRIVER=" + std::string(d) +
                                 ": OSMesa works with llvmpipe or softpipe only (unset it or pick one)");
    }
    setenv("LP_NUM_THREADS", "0", /*overwrite=*/0);
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_STENCIL_BITS, 0,
                           OSMESA_ACCUM_BITS, 0, OSMESA_PROFILE, OSMESA_COMPAT_PROFILE, 0};
    context_ = OSMesaCreateContextAttribs(attribs, nullptr);
    if (context_ == nullptr) throw std::runtime_error("OSMesaCreateContextAttribs failed");
    buffer_.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4, 0);
    make_current();
  }
  ~OsmesaBackend() override { OSMesaDestroyContext(context_); }
  OsmesaBackend(const OsmesaBackend&) = delete;
  OsmesaBackend& operator=(const OsmesaBackend&) = delete;

  void make_current() override {
    if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_))
      throw std::runtime_error("OSMesaMakeCurrent failed");
    OSMesaPixelStore(OSMESA_Y_UP, 0);
  }
  int width() const override { return width_; }
  int height() const override { return height_; }

  void read_rgb(std::vector<std::uint8_t>& rgb) override {
    glFinish();
    const std::size_t pixels = buffer_.size() / 4;
    rgb.resize(pixels * 3);
    const std::uint8_t* src = buffer_.data();
    std::uint8_t* dst = rgb.data();
    for (std::size_t i = 0; i < pixels; ++i, src += 4, dst += 3) {
      dst[0] = src[0];
      dst[1] = src[1];
      dst[2] = src[2];
    }
  }

 private:
  int width_, height_;
  OSMesaContext context_ = nullptr;
  std::vector<std::uint8_t> buffer_;  // RGBA, rows top to bottom
};

}  // namespace

std::unique_ptr<OffscreenContext> make_osmesa_context(int width, int height) {
  return std::make_unique<OsmesaBackend>(width, height);
}

}  // namespace dyadsim::render
