#pragma once
// An off-screen OpenGL context (Mesa's OSMesa, software llvmpipe) with its own RGBA8 colour
// buffer; no display, no window system. Several contexts may live in one process: each call
// that draws must first MakeCurrent() the context it means. A context is current per thread.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace tts::render {

class OsmesaContext {
 public:
  // Creates an RGBA context with a 24-bit depth and 8-bit stencil buffer for a default
  // framebuffer of width x height pixels, makes it current and checks that it offers
  // OpenGL 4.2 or newer. Throws std::runtime_error if any of that fails.
  OsmesaContext(int width, int height);
  ~OsmesaContext();
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;

  // Binds this context and its buffer to the calling thread (cheap if already bound).
  // Throws std::runtime_error if OSMesa refuses.
  void MakeCurrent();
  bool IsCurrent() const;

  int width() const;
  int height() const;
  // The default framebuffer's pixels, RGBA8, width * height * 4 bytes, row 0 at the BOTTOM
  // (OpenGL order). Valid after glFinish (or a read-back) in this context.
  const std::vector<uint8_t>& buffer() const;
  // GL_VERSION and GL_RENDERER as reported at creation, e.g. "4.5 (Compatibility Profile)
  // Mesa 22.3.6", "llvmpipe (LLVM 15.0.6, 256 bits)".
  const std::string& gl_version() const;
  const std::string& gl_renderer() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tts::render
