#pragma once
// Off-screen renderer for primitive shapes (Mesa llvmpipe through OSMesa, CPU only): colour,
// metric depth and instance segmentation of one camera view in one pass.

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "harness/render/mesh.h"
#include "robots/camera_frame.h"
#include "robots/robot_description.h"

namespace tts::render {

struct Camera {
  robots::Intrinsics K;                                           // K.width x K.height must equal the renderer's size
  Eigen::Isometry3d world_T_cam = Eigen::Isometry3d::Identity();  // OpenCV camera frame
  double near_m = 0.01;                                           // clip planes, along the optical axis
  double far_m = 10.0;
};

struct RenderShape {
  robots::Geometry geometry;  // box, sphere, cylinder or capsule
  Eigen::Isometry3d world_T_shape = Eigen::Isometry3d::Identity();
  Eigen::Vector4d rgba{0.8, 0.8, 0.8, 1.0};  // in [0, 1]; alpha is ignored (all opaque)
  uint16_t id = robots::kBackgroundId;       // written to the segmentation image
};

struct DirectionalLight {
  Eigen::Vector3d to_light_world;  // direction towards the light, world frame; need not be unit
  double intensity = 0.0;
};

// Lighting is fixed in the world (z up), so a scene shades the same from every camera.
struct RendererConfig {
  Eigen::Vector3d background_rgb{0.6, 0.6, 0.6};
  double ambient = 0.3;
  std::array<DirectionalLight, 2> lights{{{{0.4, 0.3, 1.0}, 0.6}, {{-0.6, -0.5, 0.4}, 0.25}}};
  double specular = 0.2;  // Blinn-Phong, white, exponent 32
  // Round shapes get as few facets as keep their outline within this many pixels of the true
  // one (8 to 64 around, chosen per shape and frame; see ResolutionForRadius): rendering time
  // grows steeply with triangle count. Where a curved surface faces the camera its depth is
  // within about twice this in pixel footprints (z / f metres per pixel), worse at grazing
  // angles; planar faces are exact.
  double max_tessellation_error_px = 0.5;
  // Surfaces are not flat colour: every shape carries a fixed mottle (one octave of value noise
  // over its own frame, cells of `surface_texture_cell_m`) that scales its colour by up to
  // ±surface_texture_amplitude. Like real materials it gives image trackers (point tracks,
  // optical flow) and learned models something to hold on to on a block face filling the
  // wrist camera, and it moves with the shape. It costs about half the render speed on
  // llvmpipe (docs/benchmarks.md); 0 turns it off.
  double surface_texture_amplitude = 0.12;
  double surface_texture_cell_m = 0.008;
};

// Owns an OSMesa context, a width x height framebuffer and the meshes it has drawn. Any
// number may coexist in one process; each Render makes its own context current. Not
// thread-safe; use one renderer from one thread at a time.
class Renderer {
 public:
  // Throws std::runtime_error if the OpenGL context, shaders or framebuffer can't be made.
  Renderer(int width, int height, RendererConfig config = {});
  ~Renderer();
  Renderer(Renderer&&) noexcept;
  Renderer& operator=(Renderer&&) noexcept;
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // One view of the shapes. The frame's rgb (lit), depth_m (z in the camera frame, metres, 0
  // where nothing is hit) and, if asked for, segmentation (ids, 0 for background) are
  // width x height with row 0 at the top; K and world_T_cam are copied from the camera, name
  // is left empty. Throws std::invalid_argument for a camera that doesn't fit the renderer or
  // a shape it can't draw (mesh geometry, non-positive sizes).
  robots::CameraFrame Render(const Camera& camera, const std::vector<RenderShape>& shapes,
                             bool with_segmentation = false);
  // The same into `frame`, reusing its image storage (no allocation once sized); leaves
  // frame.name alone and empties frame.segmentation when it isn't asked for. Keep the frame
  // between calls at large sizes: fresh image memory costs page faults, measured here at about
  // 20 ms per 1280x720 frame, twice the rendering.
  void RenderInto(const Camera& camera, const std::vector<RenderShape>& shapes, bool with_segmentation,
                  robots::CameraFrame& frame);

  int width() const;
  int height() const;
  const RendererConfig& config() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tts::render
