// An OpenGL context to render into, without a display. The only implementation today is
// OSMesa (Mesa's off-screen renderer, llvmpipe on the CPU); the interface is small so that
// an EGL-surfaceless backend can replace it when Mesa drops OSMesa (Mesa >= 25.1).
#pragma once

#include <memory>
#include <string>

namespace testbed::render {

class GlContext {
 public:
  virtual ~GlContext() = default;
  // Makes the context current on this thread.
  virtual void MakeCurrent() = 0;
  // GL_VERSION and GL_RENDERER, for messages.
  virtual std::string Description() const = 0;
};

// An OSMesa core-profile context, OpenGL 3.3 or later. Checks at creation that it really
// renders (clears an off-screen framebuffer to a known colour and reads it back); throws
// std::runtime_error with the reason otherwise (e.g. libGL linked before OSMesa, which
// silently gives a blank buffer).
std::unique_ptr<GlContext> CreateOsMesaContext();

}  // namespace testbed::render
