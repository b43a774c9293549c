#include "harness/render/renderer.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>

#include "common/vision/camera_model.h"
#include "harness/render/gl_api.h"
#include "harness/render/osmesa_context.h"

namespace tts::render {
namespace {

using internal::Gl;
using internal::GlApi;
using robots::Geometry;

// Per-shape data arrive as instanced attributes from one buffer written once per frame:
// changing uniforms between draws makes llvmpipe re-emit state into every screen tile, which
// cost about 0.1 ms per shape at 1280x720.
// Lighting: ambient plus two directional lights, Lambert and a white Blinn-Phong highlight
// (exponent 32 by squaring), with the viewer at infinity so half vectors are per frame. It is
// evaluated per vertex: with directional lights and an infinite viewer that is exact on flat
// faces, and it takes about 40% off a 1280x720 frame on llvmpipe compared with per pixel.
constexpr const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 i_row0;  // rows of cam_T_shape, rigid: its rotation maps normals
layout(location = 3) in vec4 i_row1;
layout(location = 4) in vec4 i_row2;
layout(location = 5) in vec3 i_albedo;
layout(location = 6) in uint i_id;
uniform mat4 u_clip_T_cam;
uniform vec3 u_to_light_cam[2];
uniform vec3 u_half_cam[2];
uniform float u_light_intensity[2];
uniform float u_ambient;
uniform float u_specular;
out vec3 v_color;
out vec3 v_local;
out float v_z_cam;
flat out uint v_id;
void main() {
  vec4 p = vec4(a_position, 1.0);
  v_local = a_position;
  vec3 p_cam = vec3(dot(i_row0, p), dot(i_row1, p), dot(i_row2, p));
  vec3 n = vec3(dot(i_row0.xyz, a_normal), dot(i_row1.xyz, a_normal), dot(i_row2.xyz, a_normal));
  vec3 c = u_ambient * i_albedo;
  for (int i = 0; i < 2; ++i) {
    float diffuse = max(dot(n, u_to_light_cam[i]), 0.0);
    float spec = max(dot(n, u_half_cam[i]), 0.0);
    spec *= spec; spec *= spec; spec *= spec; spec *= spec; spec *= spec;
    spec = diffuse > 0.0 ? spec : 0.0;
    c += u_light_intensity[i] * (diffuse * i_albedo + vec3(u_specular * spec));
  }
  v_color = min(c, 1.0);
  v_z_cam = p_cam.z;
  v_id = i_id;
  gl_Position = u_clip_T_cam * vec4(p_cam, 1.0);
}
)";

// Outputs: 0 colour, 1 camera-frame z in metres (perspective-correct interpolation keeps it
// exact on planar faces), 2 the shape's id.
constexpr const char* kFragmentShader = R"(#version 330 core
in vec3 v_color;
in vec3 v_local;
in float v_z_cam;
flat in uint v_id;
uniform float u_texture_amplitude;
uniform float u_texture_inv_cell;
layout(location = 0) out vec4 o_color;
layout(location = 1) out float o_depth;
layout(location = 2) out uint o_id;
// A pseudo-random value in [0, 1) per integer lattice point.
float Hash(vec3 cell) {
  vec3 p = fract(cell * vec3(0.1031, 0.1030, 0.0973));
  p += dot(p, p.yxz + 33.33);
  return fract((p.x + p.y) * p.z);
}
// Value noise: the lattice values, smoothly interpolated.
float Noise(vec3 x) {
  vec3 i = floor(x);
  vec3 f = fract(x);
  f = f * f * (3.0 - 2.0 * f);
  float a = mix(mix(Hash(i), Hash(i + vec3(1, 0, 0)), f.x), mix(Hash(i + vec3(0, 1, 0)), Hash(i + vec3(1, 1, 0)), f.x), f.y);
  float b = mix(mix(Hash(i + vec3(0, 0, 1)), Hash(i + vec3(1, 0, 1)), f.x), mix(Hash(i + vec3(0, 1, 1)), Hash(i + vec3(1, 1, 1)), f.x), f.y);
  return mix(a, b, f.z);
}
void main() {
  vec3 x = v_local * u_texture_inv_cell;
  float n = Noise(x);
  o_color = vec4(min(v_color * (1.0 + u_texture_amplitude * (2.0 * n - 1.0)), 1.0), 1.0);
  o_depth = v_z_cam;
  o_id = v_id;
}
)";

// One shape's instanced attributes (locations 2 to 6).
struct Instance {
  float cam_T_shape_rows[3][4];
  float albedo[3];
  uint32_t id;
};
static_assert(sizeof(Instance) == 16 * sizeof(float), "Instance must be tightly packed");

// The context's own buffer is never drawn to (the FBO is), so keep it small.
constexpr int kContextBufferSize = 16;
constexpr size_t kMaxCachedMeshes = 1024;

GLuint CompileShader(const GlApi& gl, GLenum type, const char* source) {
  const GLuint shader = gl.glCreateShader(type);
  gl.glShaderSource(shader, 1, &source, nullptr);
  gl.glCompileShader(shader);
  GLint ok = GL_FALSE;
  gl.glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    char log[2048] = {};
    gl.glGetShaderInfoLog(shader, sizeof(log), nullptr, log);
    gl.glDeleteShader(shader);
    throw std::runtime_error(std::string("Renderer: ") + (type == GL_VERTEX_SHADER ? "vertex" : "fragment") +
                             " shader failed to compile: " + log);
  }
  return shader;
}

GLuint LinkProgram(const GlApi& gl) {
  const GLuint vs = CompileShader(gl, GL_VERTEX_SHADER, kVertexShader);
  GLuint fs = 0;
  try {
    fs = CompileShader(gl, GL_FRAGMENT_SHADER, kFragmentShader);
  } catch (...) {
    gl.glDeleteShader(vs);
    throw;
  }
  const GLuint program = gl.glCreateProgram();
  gl.glAttachShader(program, vs);
  gl.glAttachShader(program, fs);
  gl.glLinkProgram(program);
  gl.glDeleteShader(vs);  // flagged; freed with the program
  gl.glDeleteShader(fs);
  GLint ok = GL_FALSE;
  gl.glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    char log[2048] = {};
    gl.glGetProgramInfoLog(program, sizeof(log), nullptr, log);
    gl.glDeleteProgram(program);
    throw std::runtime_error(std::string("Renderer: shader program failed to link: ") + log);
  }
  return program;
}

std::string Hex(GLenum value) {
  char text[16];
  std::snprintf(text, sizeof(text), "0x%04x", static_cast<unsigned>(value));
  return text;
}

Eigen::Matrix4f ToFloat(const Eigen::Matrix4d& m) { return m.cast<float>(); }

}  // namespace

struct Renderer::Impl {
  // Declared first so it is destroyed last, after every GL object below.
  OsmesaContext context{kContextBufferSize, kContextBufferSize};
  int width = 0;
  int height = 0;
  RendererConfig config;
  GpuMeshCache meshes;
  GLuint framebuffer = 0;
  GLuint color_rb = 0, depth_m_rb = 0, id_rb = 0, zbuffer_rb = 0;
  GLuint program = 0;
  GLuint instance_buffer = 0;
  GLint u_clip_T_cam = -1, u_to_light_cam = -1, u_half_cam = -1, u_light_intensity = -1, u_ambient = -1,
        u_specular = -1, u_texture_amplitude = -1, u_texture_inv_cell = -1;
  std::set<GLuint> vertex_arrays_with_instances;  // mesh VAOs already wired to instance_buffer
  // Per-frame scratch, kept to avoid allocations.
  std::vector<std::pair<GpuMeshCache::Handle, size_t>> draws;  // mesh, index into shapes
  std::vector<Instance> instances;
  std::vector<uint8_t> rgba;

  Impl(int w, int h, const RendererConfig& c) : width(w), height(h), config(c) {
    const GlApi& gl = Gl();
    try {
      CreateFramebuffer(gl);
      program = LinkProgram(gl);
      gl.glGenBuffers(1, &instance_buffer);
    } catch (...) {
      DeleteGlObjects(gl);
      throw;
    }
    const auto location = [&](const char* name) { return gl.glGetUniformLocation(program, name); };
    u_clip_T_cam = location("u_clip_T_cam");
    u_to_light_cam = location("u_to_light_cam");
    u_half_cam = location("u_half_cam");
    u_light_intensity = location("u_light_intensity");
    u_ambient = location("u_ambient");
    u_specular = location("u_specular");
    u_texture_amplitude = location("u_texture_amplitude");
    u_texture_inv_cell = location("u_texture_inv_cell");

    // Fixed state of this context. No blending, dithering or multisampling, so that the id
    // and depth targets hold exactly what the shader wrote.
    gl.glEnable(GL_DEPTH_TEST);
    gl.glDepthFunc(GL_LESS);
    gl.glEnable(GL_CULL_FACE);
    gl.glCullFace(GL_BACK);
    gl.glFrontFace(GL_CW);  // see ClipFromCamera: outside faces come out clockwise
    gl.glDisable(GL_BLEND);
    gl.glDisable(GL_DITHER);
    gl.glDisable(GL_MULTISAMPLE);
    gl.glPixelStorei(GL_PACK_ALIGNMENT, 1);
    gl.glViewport(0, 0, width, height);
    gl.glUseProgram(program);
    gl.glUniform1f(u_ambient, static_cast<float>(config.ambient));
    gl.glUniform1f(u_specular, static_cast<float>(config.specular));
    gl.glUniform1f(u_texture_amplitude, static_cast<float>(config.surface_texture_amplitude));
    gl.glUniform1f(u_texture_inv_cell, static_cast<float>(1.0 / config.surface_texture_cell_m));
    const float intensity[2] = {static_cast<float>(config.lights[0].intensity),
                                static_cast<float>(config.lights[1].intensity)};
    gl.glUniform1fv(u_light_intensity, 2, intensity);
    if (const GLenum error = gl.glGetError(); error != GL_NO_ERROR) {
      DeleteGlObjects(gl);
      throw std::runtime_error("Renderer: OpenGL error " + Hex(error) + " while setting up the context");
    }
  }

  ~Impl() {
    context.MakeCurrent();
    DeleteGlObjects(Gl());
  }

  void CreateFramebuffer(const GlApi& gl) {
    gl.glGenFramebuffers(1, &framebuffer);
    gl.glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    const auto attach = [&](GLuint& rb, GLenum format, GLenum attachment) {
      gl.glGenRenderbuffers(1, &rb);
      gl.glBindRenderbuffer(GL_RENDERBUFFER, rb);
      gl.glRenderbufferStorage(GL_RENDERBUFFER, format, width, height);
      gl.glFramebufferRenderbuffer(GL_FRAMEBUFFER, attachment, GL_RENDERBUFFER, rb);
    };
    attach(color_rb, GL_RGBA8, GL_COLOR_ATTACHMENT0);
    attach(depth_m_rb, GL_R32F, GL_COLOR_ATTACHMENT1);
    attach(id_rb, GL_R16UI, GL_COLOR_ATTACHMENT2);
    attach(zbuffer_rb, GL_DEPTH_COMPONENT24, GL_DEPTH_ATTACHMENT);
    const GLenum status = gl.glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
      throw std::runtime_error("Renderer: framebuffer of " + std::to_string(width) + "x" + std::to_string(height) +
                               " (RGBA8, R32F, R16UI, DEPTH24) is incomplete, status " + Hex(status));
    }
  }

  void DeleteGlObjects(const GlApi& gl) {
    if (program != 0) gl.glDeleteProgram(program);
    if (instance_buffer != 0) gl.glDeleteBuffers(1, &instance_buffer);
    for (GLuint* rb : {&color_rb, &depth_m_rb, &id_rb, &zbuffer_rb}) {
      if (*rb != 0) gl.glDeleteRenderbuffers(1, rb);
    }
    if (framebuffer != 0) gl.glDeleteFramebuffers(1, &framebuffer);
    program = instance_buffer = framebuffer = color_rb = depth_m_rb = id_rb = zbuffer_rb = 0;
  }

  // Facets for the shape's apparent size: its radius in pixels where it comes nearest.
  MeshResolution Resolution(const Camera& camera, const Eigen::Isometry3d& cam_T_world,
                            const RenderShape& shape) const {
    const Geometry& g = shape.geometry;
    double bound_m = g.radius_m;  // bounding sphere about the shape's origin
    if (g.type == Geometry::Type::kCylinder) bound_m = std::hypot(g.radius_m, g.length_m / 2);
    if (g.type == Geometry::Type::kCapsule) bound_m = g.radius_m + g.length_m / 2;
    const double z = (cam_T_world * shape.world_T_shape.translation()).z();
    const double nearest_z = std::max(z - bound_m, camera.near_m);
    const double radius_px = std::max(camera.K.fx, camera.K.fy) * g.radius_m / nearest_z;
    return ResolutionForRadius(radius_px, config.max_tessellation_error_px);
  }

  // Points attributes 2 to 6 of a mesh's vertex array at the instance buffer, once.
  void WireInstances(const GlApi& gl, GLuint vertex_array) {
    if (!vertex_arrays_with_instances.insert(vertex_array).second) return;
    gl.glBindVertexArray(vertex_array);
    gl.glBindBuffer(GL_ARRAY_BUFFER, instance_buffer);
    constexpr GLsizei kStride = sizeof(Instance);
    for (GLuint row = 0; row < 3; ++row) {
      gl.glVertexAttribPointer(2 + row, 4, GL_FLOAT, GL_FALSE, kStride,
                               reinterpret_cast<const void*>(row * 4 * sizeof(float)));
    }
    gl.glVertexAttribPointer(5, 3, GL_FLOAT, GL_FALSE, kStride,
                             reinterpret_cast<const void*>(offsetof(Instance, albedo)));
    gl.glVertexAttribIPointer(6, 1, GL_UNSIGNED_INT, kStride, reinterpret_cast<const void*>(offsetof(Instance, id)));
    for (GLuint location = 2; location <= 6; ++location) {
      gl.glEnableVertexAttribArray(location);
      gl.glVertexAttribDivisor(location, 1);
    }
  }

  // One instanced draw per distinct mesh, all per-shape data in one buffer upload.
  void DrawShapes(const GlApi& gl, const Camera& camera, const Eigen::Isometry3d& cam_T_world,
                  const std::vector<RenderShape>& shapes) {
    // Scenes with ever new sizes (randomised objects) would otherwise grow the cache without end.
    if (meshes.size() > kMaxCachedMeshes) {
      meshes.Clear();
      vertex_arrays_with_instances.clear();
    }
    draws.clear();
    for (size_t i = 0; i < shapes.size(); ++i) {
      const Geometry& g = shapes[i].geometry;
      draws.emplace_back(meshes.Get(g, Resolution(camera, cam_T_world, shapes[i])), i);
    }
    std::stable_sort(draws.begin(), draws.end(),
                     [](const auto& a, const auto& b) { return a.first.vertex_array < b.first.vertex_array; });
    instances.resize(draws.size());
    for (size_t k = 0; k < draws.size(); ++k) {
      const RenderShape& shape = shapes[draws[k].second];
      // Composed in double, so that far-from-origin worlds keep their precision.
      const Eigen::Matrix4d cam_T_shape = (cam_T_world * shape.world_T_shape).matrix();
      Instance& instance = instances[k];
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 4; ++c) instance.cam_T_shape_rows[r][c] = static_cast<float>(cam_T_shape(r, c));
      }
      for (int c = 0; c < 3; ++c) instance.albedo[c] = static_cast<float>(shape.rgba[c]);
      instance.id = shape.id;
    }
    if (instances.empty()) return;
    gl.glBindBuffer(GL_ARRAY_BUFFER, instance_buffer);
    gl.glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(instances.size() * sizeof(Instance)), instances.data(),
                    GL_STREAM_DRAW);
    for (size_t first = 0; first < draws.size();) {
      size_t end = first + 1;
      while (end < draws.size() && draws[end].first.vertex_array == draws[first].first.vertex_array) ++end;
      const GpuMeshCache::Handle mesh = draws[first].first;
      WireInstances(gl, mesh.vertex_array);
      gl.glBindVertexArray(mesh.vertex_array);
      gl.glDrawElementsInstancedBaseInstance(GL_TRIANGLES, mesh.index_count, GL_UNSIGNED_INT, nullptr,
                                             static_cast<GLsizei>(end - first), static_cast<GLuint>(first));
      first = end;
    }
  }

  void Render(const Camera& camera, const std::vector<RenderShape>& shapes, bool with_segmentation,
              robots::CameraFrame& frame) {
    if (camera.K.width != width || camera.K.height != height) {
      throw std::invalid_argument("Renderer::Render: expected intrinsics for " + std::to_string(width) + "x" +
                                  std::to_string(height) + ", got " + std::to_string(camera.K.width) + "x" +
                                  std::to_string(camera.K.height));
    }
    const Eigen::Matrix4f clip_T_cam = ToFloat(vision::ClipFromCamera(camera.K, camera.near_m, camera.far_m));
    const Eigen::Isometry3d cam_T_world = camera.world_T_cam.inverse();

    context.MakeCurrent();
    const GlApi& gl = Gl();
    gl.glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    // The id target is left out when nobody reads it, which saves its writes.
    const GLenum all_targets[3] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2};
    const GLenum no_ids[3] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_NONE};
    gl.glDrawBuffers(3, with_segmentation ? all_targets : no_ids);
    const float background[4] = {static_cast<float>(config.background_rgb.x()),
                                 static_cast<float>(config.background_rgb.y()),
                                 static_cast<float>(config.background_rgb.z()), 1.0f};
    const float zero_depth[4] = {0, 0, 0, 0};
    const GLuint zero_id[4] = {robots::kBackgroundId, 0, 0, 0};
    const float far_z = 1.0f;
    gl.glClearBufferfv(GL_COLOR, 0, background);
    gl.glClearBufferfv(GL_COLOR, 1, zero_depth);
    if (with_segmentation) gl.glClearBufferuiv(GL_COLOR, 2, zero_id);
    gl.glClearBufferfv(GL_DEPTH, 0, &far_z);

    gl.glUniformMatrix4fv(u_clip_T_cam, 1, GL_FALSE, clip_T_cam.data());  // column-major
    float to_light[6], half[6];
    for (int i = 0; i < 2; ++i) {
      const Eigen::Vector3d& d = config.lights[i].to_light_world;
      const Eigen::Vector3d l = d.norm() > 0 ? (cam_T_world.linear() * d.normalized()).eval() : Eigen::Vector3d::Zero();
      const Eigen::Vector3d h = (l - Eigen::Vector3d::UnitZ()).normalized();  // eye along -z
      for (int k = 0; k < 3; ++k) {
        to_light[3 * i + k] = static_cast<float>(l[k]);
        half[3 * i + k] = static_cast<float>(h[k]);
      }
    }
    gl.glUniform3fv(u_to_light_cam, 2, to_light);
    gl.glUniform3fv(u_half_cam, 2, half);

    DrawShapes(gl, camera, cam_T_world, shapes);
    gl.glBindVertexArray(0);

    // Framebuffer row j is image row j (see ClipFromCamera), so the rows need no flipping.
    const size_t pixels = static_cast<size_t>(width) * height;
    rgba.resize(pixels * 4);
    gl.glReadBuffer(GL_COLOR_ATTACHMENT0);
    gl.glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    Resize(frame.rgb);
    // Reading RGBA and dropping alpha here is faster than Mesa's GL_RGB read-back path.
    const uint8_t* src = rgba.data();
    uint8_t* dst = frame.rgb.data.data();
    for (size_t i = 0; i < pixels; ++i, src += 4, dst += 3) {
      dst[0] = src[0];
      dst[1] = src[1];
      dst[2] = src[2];
    }
    Resize(frame.depth_m);
    gl.glReadBuffer(GL_COLOR_ATTACHMENT1);
    gl.glReadPixels(0, 0, width, height, GL_RED, GL_FLOAT, frame.depth_m.data.data());
    if (with_segmentation) {
      Resize(frame.segmentation);
      gl.glReadBuffer(GL_COLOR_ATTACHMENT2);
      gl.glReadPixels(0, 0, width, height, GL_RED_INTEGER, GL_UNSIGNED_SHORT, frame.segmentation.data.data());
    } else {
      frame.segmentation.width = frame.segmentation.height = 0;
      frame.segmentation.data.clear();
    }
    if (const GLenum error = gl.glGetError(); error != GL_NO_ERROR) {
      throw std::runtime_error("Renderer::Render: OpenGL error " + Hex(error));
    }
    frame.K = camera.K;
    frame.world_T_cam = camera.world_T_cam;
  }

  template <typename T, int kChannels>
  void Resize(robots::Image<T, kChannels>& image) const {
    image.width = width;
    image.height = height;
    image.data.resize(static_cast<size_t>(width) * height * kChannels);
  }
};

Renderer::Renderer(int width, int height, RendererConfig config) {
  if (width <= 0 || height <= 0) {
    throw std::invalid_argument("Renderer: expected a positive size, got " + std::to_string(width) + "x" +
                                std::to_string(height));
  }
  if (!(config.surface_texture_cell_m > 0) || !(config.surface_texture_amplitude >= 0))
    throw std::invalid_argument("Renderer: surface_texture_cell_m must be > 0 and surface_texture_amplitude >= 0");
  impl_ = std::make_unique<Impl>(width, height, config);
}

Renderer::~Renderer() = default;
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;

robots::CameraFrame Renderer::Render(const Camera& camera, const std::vector<RenderShape>& shapes,
                                     bool with_segmentation) {
  robots::CameraFrame frame;
  RenderInto(camera, shapes, with_segmentation, frame);
  return frame;
}

void Renderer::RenderInto(const Camera& camera, const std::vector<RenderShape>& shapes, bool with_segmentation,
                          robots::CameraFrame& frame) {
  impl_->Render(camera, shapes, with_segmentation, frame);
}

int Renderer::width() const { return impl_->width; }
int Renderer::height() const { return impl_->height; }
const RendererConfig& Renderer::config() const { return impl_->config; }

}  // namespace tts::render
