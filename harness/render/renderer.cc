#include "harness/render/renderer.h"

#include <cstdio>
#include <stdexcept>
#include <string>

#include "harness/render/camera_model.h"
#include "harness/render/gl_api.h"
#include "harness/render/osmesa_context.h"

namespace tts::render {
namespace {

using internal::Gl;
using internal::GlApi;

constexpr const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
uniform mat4 u_cam_T_shape;  // rigid: its rotation also maps normals
uniform mat4 u_clip_T_cam;
out vec3 v_p_cam;
out vec3 v_n_cam;
void main() {
  vec4 p_cam = u_cam_T_shape * vec4(a_position, 1.0);
  v_p_cam = p_cam.xyz;
  v_n_cam = mat3(u_cam_T_shape) * a_normal;
  gl_Position = u_clip_T_cam * p_cam;
}
)";

// Outputs: 0 lit colour, 1 camera-frame z in metres (perspective-correct interpolation keeps
// it exact on planar faces), 2 the shape's id.
constexpr const char* kFragmentShader = R"(#version 330 core
in vec3 v_p_cam;
in vec3 v_n_cam;
uniform vec3 u_albedo;
uniform uint u_id;
uniform vec3 u_to_light_cam[2];
uniform float u_light_intensity[2];
uniform float u_ambient;
uniform float u_specular;
uniform float u_shininess;
layout(location = 0) out vec4 o_color;
layout(location = 1) out float o_depth;
layout(location = 2) out uint o_id;
void main() {
  vec3 n = normalize(v_n_cam);
  vec3 to_eye = normalize(-v_p_cam);
  vec3 c = u_ambient * u_albedo;
  for (int i = 0; i < 2; ++i) {
    float diffuse = max(dot(n, u_to_light_cam[i]), 0.0);
    vec3 h = normalize(u_to_light_cam[i] + to_eye);
    float spec = diffuse > 0.0 ? pow(max(dot(n, h), 0.0), u_shininess) : 0.0;
    c += u_light_intensity[i] * (diffuse * u_albedo + vec3(u_specular * spec));
  }
  o_color = vec4(clamp(c, 0.0, 1.0), 1.0);
  o_depth = v_p_cam.z;
  o_id = u_id;
}
)";

// The context's own buffer is never drawn to (the FBO is), so keep it small.
constexpr int kContextBufferSize = 16;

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
    throw std::runtime_error(std::string("Renderer: ") +
                             (type == GL_VERTEX_SHADER ? "vertex" : "fragment") +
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
  GLint u_cam_T_shape = -1, u_clip_T_cam = -1, u_albedo = -1, u_id = -1, u_to_light_cam = -1,
        u_light_intensity = -1, u_ambient = -1, u_specular = -1, u_shininess = -1;
  std::vector<uint8_t> rgba;  // read-back scratch

  Impl(int w, int h, const RendererConfig& c)
      : width(w), height(h), config(c), meshes(c.mesh_resolution) {
    const GlApi& gl = Gl();
    try {
      CreateFramebuffer(gl);
      program = LinkProgram(gl);
    } catch (...) {
      DeleteGlObjects(gl);
      throw;
    }
    const auto location = [&](const char* name) { return gl.glGetUniformLocation(program, name); };
    u_cam_T_shape = location("u_cam_T_shape");
    u_clip_T_cam = location("u_clip_T_cam");
    u_albedo = location("u_albedo");
    u_id = location("u_id");
    u_to_light_cam = location("u_to_light_cam");
    u_light_intensity = location("u_light_intensity");
    u_ambient = location("u_ambient");
    u_specular = location("u_specular");
    u_shininess = location("u_shininess");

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
    gl.glUniform1f(u_shininess, static_cast<float>(config.shininess));
    const float intensity[2] = {static_cast<float>(config.lights[0].intensity),
                                static_cast<float>(config.lights[1].intensity)};
    gl.glUniform1fv(u_light_intensity, 2, intensity);
    if (const GLenum error = gl.glGetError(); error != GL_NO_ERROR) {
      DeleteGlObjects(gl);
      throw std::runtime_error("Renderer: OpenGL error " + Hex(error) +
                               " while setting up the context");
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
      throw std::runtime_error("Renderer: framebuffer of " + std::to_string(width) + "x" +
                               std::to_string(height) +
                               " (RGBA8, R32F, R16UI, DEPTH24) is incomplete, status " +
                               Hex(status));
    }
  }

  void DeleteGlObjects(const GlApi& gl) {
    if (program != 0) gl.glDeleteProgram(program);
    for (GLuint* rb : {&color_rb, &depth_m_rb, &id_rb, &zbuffer_rb}) {
      if (*rb != 0) gl.glDeleteRenderbuffers(1, rb);
    }
    if (framebuffer != 0) gl.glDeleteFramebuffers(1, &framebuffer);
    program = framebuffer = color_rb = depth_m_rb = id_rb = zbuffer_rb = 0;
  }

  void Render(const Camera& camera, const std::vector<RenderShape>& shapes, bool with_segmentation,
              robots::CameraFrame& frame) {
    if (camera.K.width != width || camera.K.height != height) {
      throw std::invalid_argument("Renderer::Render: expected intrinsics for " +
                                  std::to_string(width) + "x" + std::to_string(height) +
                                  ", got " + std::to_string(camera.K.width) + "x" +
                                  std::to_string(camera.K.height));
    }
    const Eigen::Matrix4f clip_T_cam = ToFloat(ClipFromCamera(camera.K, camera.near_m, camera.far_m));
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
    float to_light[6];
    for (int i = 0; i < 2; ++i) {
      Eigen::Vector3d d = config.lights[i].to_light_world;
      d = d.norm() > 0 ? (cam_T_world.linear() * d.normalized()).eval() : Eigen::Vector3d::Zero();
      for (int k = 0; k < 3; ++k) to_light[3 * i + k] = static_cast<float>(d[k]);
    }
    gl.glUniform3fv(u_to_light_cam, 2, to_light);

    for (const RenderShape& shape : shapes) {
      const GpuMeshCache::Handle mesh = meshes.Get(shape.geometry);
      // Composed in double, so that far-from-origin worlds keep their precision.
      const Eigen::Matrix4f cam_T_shape = ToFloat((cam_T_world * shape.world_T_shape).matrix());
      const float albedo[3] = {static_cast<float>(shape.rgba.x()), static_cast<float>(shape.rgba.y()),
                               static_cast<float>(shape.rgba.z())};
      gl.glUniformMatrix4fv(u_cam_T_shape, 1, GL_FALSE, cam_T_shape.data());
      gl.glUniform3fv(u_albedo, 1, albedo);
      gl.glUniform1ui(u_id, shape.id);
      gl.glBindVertexArray(mesh.vertex_array);
      gl.glDrawElements(GL_TRIANGLES, mesh.index_count, GL_UNSIGNED_INT, nullptr);
    }
    gl.glBindVertexArray(0);

    // Framebuffer row j is image row j (see ClipFromCamera), so the rows need no flipping.
    const size_t pixels = static_cast<size_t>(width) * height;
    rgba.resize(pixels * 4);
    gl.glReadBuffer(GL_COLOR_ATTACHMENT0);
    gl.glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    Resize(frame.rgb);
    for (size_t i = 0; i < pixels; ++i) {
      frame.rgb.data[3 * i + 0] = rgba[4 * i + 0];
      frame.rgb.data[3 * i + 1] = rgba[4 * i + 1];
      frame.rgb.data[3 * i + 2] = rgba[4 * i + 2];
    }
    Resize(frame.depth_m);
    gl.glReadBuffer(GL_COLOR_ATTACHMENT1);
    gl.glReadPixels(0, 0, width, height, GL_RED, GL_FLOAT, frame.depth_m.data.data());
    if (with_segmentation) {
      Resize(frame.segmentation);
      gl.glReadBuffer(GL_COLOR_ATTACHMENT2);
      gl.glReadPixels(0, 0, width, height, GL_RED_INTEGER, GL_UNSIGNED_SHORT,
                      frame.segmentation.data.data());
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
    throw std::invalid_argument("Renderer: expected a positive size, got " + std::to_string(width) +
                                "x" + std::to_string(height));
  }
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

void Renderer::RenderInto(const Camera& camera, const std::vector<RenderShape>& shapes,
                          bool with_segmentation, robots::CameraFrame& frame) {
  impl_->Render(camera, shapes, with_segmentation, frame);
}

int Renderer::width() const { return impl_->width; }
int Renderer::height() const { return impl_->height; }
const RendererConfig& Renderer::config() const { return impl_->config; }

}  // namespace tts::render
