// OSMesa context. Only render/ includes GL; link OSMesa alone (pkg-config osmesa).
#include "render/gl_context.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <array>
#include <stdexcept>
#include <vector>

namespace testbed::render {
namespace {

class OsMesaContext final : public GlContext {
 public:
  OsMesaContext() {
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24,
                           OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
    ctx_ = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!ctx_) throw std::runtime_error("OSMesa: cannot create an OpenGL 3.3 core context");
    try {
      MakeCurrent();
      CheckRenders();
    } catch (...) {
      OSMesaDestroyContext(ctx_);  // the destructor does not run for a throwing constructor
      throw;
    }
  }
  ~OsMesaContext() override { OSMesaDestroyContext(ctx_); }

  void MakeCurrent() override {
    // Rendering goes to the renderer's own framebuffers; this buffer only anchors the context.
    if (!OSMesaMakeCurrent(ctx_, anchor_.data(), GL_UNSIGNED_BYTE, 4, 4)) {
      throw std::runtime_error("OSMesa: cannot make the context current");
    }
  }

  std::string Description() const override {
    const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    return std::string(version ? version : "?") + " on " + (renderer ? renderer : "?");
  }

 private:
  // Clears an off-screen framebuffer to a known colour and reads it back.
  void CheckRenders() {
    GLuint fbo = 0, rb = 0;
    glGenFramebuffers(1, &fbo);
    glGenRenderbuffers(1, &rb);
    glBindRenderbuffer(GL_RENDERBUFFER, rb);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, 4, 4);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb);
    const bool complete = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
    glViewport(0, 0, 4, 4);
    glClearColor(0.2f, 0.4f, 0.6f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    std::array<unsigned char, 4> px{};
    glReadPixels(1, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDeleteRenderbuffers(1, &rb);
    glDeleteFramebuffers(1, &fbo);
    const auto near = [](int got, int want) { return got >= want - 2 && got <= want + 2; };
    if (!complete || !near(px[0], 51) || !near(px[1], 102) || !near(px[2], 153)) {
      throw std::runtime_error(
          "OSMesa context does not render (a cleared framebuffer read back as " +
          std::to_string(px[0]) + "," + std::to_string(px[1]) + "," + std::to_string(px[2]) +
          "); is libGL or libOpenGL linked before libOSMesa? Link OSMesa alone. Context: " +
          Description());
    }
  }

  OSMesaContext ctx_ = nullptr;
  std::vector<unsigned char> anchor_ = std::vector<unsigned char>(4 * 4 * 4);
};

}  // namespace

std::unique_ptr<GlContext> CreateOsMesaContext() { return std::make_unique<OsMesaContext>(); }

}  // namespace testbed::render
