// The OSMesa back-end (Debian libosmesa6, gallium llvmpipe). Only libOSMesa is linked: it
// exports every gl* entry point itself (specs/platform.md section 4).
#include <GL/osmesa.h>

#include <cstdlib>
#include <stdexcept>
#include <vector>

#include "render/offscreen_context.hpp"

namespace testbed::render {

namespace {

class OsMesaContext final : public OffscreenContext {
 public:
  OsMesaContext(int width, int height)
      : width_(width), height_(height), pixels_(static_cast<std::size_t>(width) * height * 4) {
    // llvmpipe starts one rasteriser thread per CPU unless told otherwise; in the calling
    // thread it is as fast for scenes this small, and renders running beside training
    // runs or each other then do not oversubscribe the cores. A user's setting wins.
    setenv("LP_NUM_THREADS", "0", 0);
    context_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
    if (context_ == nullptr) throw std::runtime_error("OSMesa: cannot create a context");
    if (!OSMesaMakeCurrent(context_, pixels_.data(), GL_UNSIGNED_BYTE, width, height)) {
      OSMesaDestroyContext(context_);
      throw std::runtime_error("OSMesa: cannot make the context current");
    }
    // Row 0 of the buffer is the top of the image, as PNG and ffmpeg want it.
    OSMesaPixelStore(OSMESA_Y_UP, 0);
  }
  ~OsMesaContext() override { OSMesaDestroyContext(context_); }
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

  int width() const override { return width_; }
  int height() const override { return height_; }
  const std::uint8_t* finish() override {
    // After glFinish the pixels are in our buffer; there is nothing to read back.
    glFinish();
    return pixels_.data();
  }
  std::string renderer() const override {
    const auto* r = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    return r == nullptr ? "unknown" : r;
  }

 private:
  int width_, height_;
  std::vector<std::uint8_t> pixels_;
  OSMesaContext context_ = nullptr;
};

}  // namespace

std::unique_ptr<OffscreenContext> make_osmesa_context(int width, int height) {
  return std::make_unique<OsMesaContext>(width, height);
}

}  // namespace testbed::render
