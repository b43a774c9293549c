#include "harness/render/gl_api.h"

#include <GL/osmesa.h>

#include <stdexcept>
#include <string>

namespace tts::render::internal {
namespace {

GlApi Load() {
  GlApi api;
#define TTS_RENDER_GL_LOAD(name, type)                                                        \
  api.name = reinterpret_cast<decltype(api.name)>(OSMesaGetProcAddress(#name));               \
  if (api.name == nullptr) {                                                                  \
    throw std::runtime_error("OSMesaGetProcAddress found no OpenGL function '" #name          \
                             "'; the renderer needs Mesa's OSMesa with OpenGL 4.2 or newer"); \
  }
  TTS_RENDER_GL_FUNCTIONS(TTS_RENDER_GL_LOAD)
#undef TTS_RENDER_GL_LOAD
  return api;
}

}  // namespace

const GlApi& Gl() {
  static const GlApi api = Load();  // thread-safe one-time initialisation
  return api;
}

}  // namespace tts::render::internal
