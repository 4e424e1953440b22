#pragma once
// Where frames are drawn: an OpenGL (compatibility profile) context that needs no display.
// Drawing code issues plain GL calls and never names the back-end, so a second one (EGL
// surfaceless, for Mesa releases without OSMesa: specs/platform.md section 4) can replace
// OSMesa by implementing this interface alone.
#include <cstdint>
#include <memory>
#include <string>

namespace testbed::render {

class OffscreenContext {
 public:
  virtual ~OffscreenContext() = default;
  virtual int width() const = 0;
  virtual int height() const = 0;
  // Waits for the GL commands issued so far and returns the frame's pixels: RGBA8, row 0
  // at the top, valid until the next GL call.
  virtual const std::uint8_t* finish() = 0;
  // GL_RENDERER, for benchmark reports.
  virtual std::string renderer() const = 0;
};

// The OSMesa (llvmpipe) context, made current in the calling thread. Throws
// std::runtime_error when Mesa cannot create it. Sizes are the caller's to validate.
std::unique_ptr<OffscreenContext> make_osmesa_context(int width, int height);

}  // namespace testbed::render
