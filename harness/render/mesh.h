#pragma once
// Triangle meshes for the primitive shapes of robots::Geometry, and a per-context cache of
// them in GPU buffers. Meshes are in the shape frame, metres; cylinder and capsule run along
// the shape's z and are centred on its origin.

#include <cstdint>
#include <map>
#include <tuple>
#include <vector>

#include "robots/robot_description.h"

namespace tts::render {

struct MeshResolution {
  int slices = 32;  // around the axis of a sphere, cylinder or capsule
  int stacks = 16;  // pole to pole of a sphere (and of a capsule's two caps together); even
};

// The coarsest resolution, from a fixed ladder of 8 to 64 slices (stacks = slices / 2), whose
// polygon stays within max_error_px of a circle of radius_px pixels (the sagitta
// r (1 - cos(pi / slices))). Rendering time grows steeply with triangle count, so round shapes
// are tessellated for their size on screen.
MeshResolution ResolutionForRadius(double radius_px, double max_error_px);

struct TriangleMesh {
  // Interleaved per vertex: x y z nx ny nz (position in metres, unit outward normal).
  std::vector<float> vertices;
  // Three per triangle, counter-clockwise seen from outside.
  std::vector<uint32_t> indices;

  static constexpr int kFloatsPerVertex = 6;
  size_t vertex_count() const { return vertices.size() / kFloatsPerVertex; }
  size_t triangle_count() const { return indices.size() / 3; }
};

// Throws std::invalid_argument for kMesh geometry (not supported yet) and for sizes that are
// not positive (capsule length may be 0).
TriangleMesh MakeMesh(const robots::Geometry& geometry, const MeshResolution& resolution = {});

// Meshes uploaded once per distinct geometry (type, sizes, resolution) into vertex and index
// buffers of the context that is current. Every call, and the destructor, must run with that same
// context current: GL objects belong to one context.
class GpuMeshCache {
 public:
  struct Handle {
    uint32_t vertex_array = 0;  // an OpenGL vertex array object name
    int32_t index_count = 0;    // unsigned 32-bit indices, drawn as triangles
  };

  GpuMeshCache() = default;
  ~GpuMeshCache();
  GpuMeshCache(const GpuMeshCache&) = delete;
  GpuMeshCache& operator=(const GpuMeshCache&) = delete;

  // The uploaded mesh for this geometry, building and uploading it on first use. Attribute
  // 0 is the position, attribute 1 the normal. Boxes ignore the resolution.
  Handle Get(const robots::Geometry& geometry, const MeshResolution& resolution = {});
  size_t size() const { return entries_.size(); }
  // Deletes every uploaded mesh; handles from earlier Get calls become invalid.
  void Clear();

 private:
  using Key = std::tuple<int, double, double, double, int, int>;
  struct Entry {
    Handle handle;
    uint32_t vertex_buffer = 0;
    uint32_t index_buffer = 0;
  };
  std::map<Key, Entry> entries_;
};

}  // namespace tts::render
