#include "harness/render/osmesa_context.h"

#include <GL/osmesa.h>

#include <stdexcept>

#include "harness/render/gl_api.h"

namespace tts::render {

struct OsmesaContext::Impl {
  OSMesaContext context = nullptr;
  int width = 0;
  int height = 0;
  std::vector<uint8_t> buffer;
  std::string gl_version;
  std::string gl_renderer;
};

OsmesaContext::OsmesaContext(int width, int height) : impl_(std::make_unique<Impl>()) {
  if (width <= 0 || height <= 0) {
    throw std::runtime_error("OsmesaContext: expected a positive buffer size, got " + std::to_string(width) + "x" +
                             std::to_string(height));
  }
  impl_->width = width;
  impl_->height = height;
  impl_->buffer.assign(static_cast<size_t>(width) * height * 4, 0);
  impl_->context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (impl_->context == nullptr) {
    throw std::runtime_error(
        "OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL) failed: is Mesa's libOSMesa "
        "(libosmesa6) installed and working?");
  }
  try {
    MakeCurrent();
    const internal::GlApi& gl = internal::Gl();
    GLint major = 0, minor = 0;
    gl.glGetIntegerv(GL_MAJOR_VERSION, &major);
    gl.glGetIntegerv(GL_MINOR_VERSION, &minor);
    const auto* version = reinterpret_cast<const char*>(gl.glGetString(GL_VERSION));
    const auto* renderer = reinterpret_cast<const char*>(gl.glGetString(GL_RENDERER));
    impl_->gl_version = version ? version : "?";
    impl_->gl_renderer = renderer ? renderer : "?";
    if (major * 10 + minor < 42) {
      throw std::runtime_error("OSMesa context offers OpenGL " + impl_->gl_version + " (" + impl_->gl_renderer +
                               "); the renderer needs OpenGL 4.2 or newer");
    }
  } catch (...) {
    OSMesaDestroyContext(impl_->context);
    throw;
  }
}

OsmesaContext::~OsmesaContext() {
  if (impl_ == nullptr) return;
  // Unbind first so that no thread is left with a dangling current context.
  if (IsCurrent()) OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(impl_->context);
}

void OsmesaContext::MakeCurrent() {
  if (IsCurrent()) return;
  if (!OSMesaMakeCurrent(impl_->context, impl_->buffer.data(), GL_UNSIGNED_BYTE, impl_->width, impl_->height)) {
    throw std::runtime_error("OSMesaMakeCurrent failed for a " + std::to_string(impl_->width) + "x" +
                             std::to_string(impl_->height) + " RGBA buffer");
  }
}

bool OsmesaContext::IsCurrent() const { return OSMesaGetCurrentContext() == impl_->context; }

int OsmesaContext::width() const { return impl_->width; }
int OsmesaContext::height() const { return impl_->height; }
const std::vector<uint8_t>& OsmesaContext::buffer() const { return impl_->buffer; }
const std::string& OsmesaContext::gl_version() const { return impl_->gl_version; }
const std::string& OsmesaContext::gl_renderer() const { return impl_->gl_renderer; }

}  // namespace tts::render
