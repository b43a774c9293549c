#include "harness/render/mesh.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "harness/render/gl_api.h"

namespace tts::render {
namespace {

using robots::Geometry;

// One ring of a surface of revolution about z: radius, height, and the normal's radial and
// axial parts. `join_previous` false starts a new strip, which makes a hard edge.
struct Ring {
  double radius, z, normal_radial, normal_z;
  bool join_previous;
};

void AddVertex(TriangleMesh& mesh, double x, double y, double z, double nx, double ny, double nz) {
  for (double value : {x, y, z, nx, ny, nz}) mesh.vertices.push_back(static_cast<float>(value));
}

// Sweeps the rings, ordered from top (+z) to bottom, around z. Triangles between a ring and
// the next are counter-clockwise seen from outside (their normal points away from the axis
// on the side, up on a top cap, down on a bottom cap).
void Lathe(const std::vector<Ring>& rings, int slices, TriangleMesh& mesh) {
  std::vector<uint32_t> first(rings.size());
  for (size_t r = 0; r < rings.size(); ++r) {
    first[r] = static_cast<uint32_t>(mesh.vertex_count());
    for (int s = 0; s <= slices; ++s) {  // the seam vertex is repeated so every slice is alike
      const double phi = 2.0 * M_PI * s / slices;
      const double c = std::cos(phi), sn = std::sin(phi);
      AddVertex(mesh, rings[r].radius * c, rings[r].radius * sn, rings[r].z, rings[r].normal_radial * c,
                rings[r].normal_radial * sn, rings[r].normal_z);
    }
  }
  for (size_t r = 1; r < rings.size(); ++r) {
    if (!rings[r].join_previous) continue;
    const uint32_t a = first[r - 1], b = first[r];
    for (int s = 0; s < slices; ++s) {
      // Skip the zero-area triangle at a pole or at the centre of a cap.
      if (rings[r - 1].radius > 0) {
        mesh.indices.insert(mesh.indices.end(), {a + s, b + s + 1, a + s + 1});
      }
      if (rings[r].radius > 0) {
        mesh.indices.insert(mesh.indices.end(), {a + s, b + s, b + s + 1});
      }
    }
  }
}

// Hemispherical caps of a capsule (length 0 gives a sphere) from the top pole to the bottom
// pole; the equator is doubled into two rings joined by the cylindrical side.
std::vector<Ring> RoundedRings(double radius, double length, int stacks) {
  std::vector<Ring> rings;
  const int half = stacks / 2;
  for (int i = 0; i <= stacks; ++i) {
    const double theta = M_PI * i / stacks;  // from +z
    const double nr = std::sin(theta), nz = std::cos(theta);
    const double r = i == 0 || i == stacks ? 0.0 : radius * nr;
    const double offset = i < half ? length / 2 : -length / 2;
    if (i == half) {
      rings.push_back({radius, length / 2, 1.0, 0.0, true});
      if (length > 0) rings.push_back({radius, -length / 2, 1.0, 0.0, true});
    } else {
      rings.push_back({r, radius * nz + offset, nr, nz, true});
    }
  }
  return rings;
}

void AddBox(const Eigen::Vector3d& size, TriangleMesh& mesh) {
  const Eigen::Vector3d h = size / 2;
  for (int axis = 0; axis < 3; ++axis) {
    for (double sign : {1.0, -1.0}) {
      // Face with outward normal sign * e_axis; (t1, t2, n) is right-handed, so the corners
      // in (t1, t2) order (-,-) (+,-) (+,+) (-,+) are counter-clockwise seen from outside.
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      n[axis] = sign;
      Eigen::Vector3d t1 = Eigen::Vector3d::Zero(), t2 = Eigen::Vector3d::Zero();
      t1[(axis + 1) % 3] = 1.0;
      t2 = n.cross(t1);
      const uint32_t base = static_cast<uint32_t>(mesh.vertex_count());
      for (auto [a, b] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
        const Eigen::Vector3d p = (n + a * t1 + b * t2).cwiseProduct(h);
        AddVertex(mesh, p.x(), p.y(), p.z(), n.x(), n.y(), n.z());
      }
      mesh.indices.insert(mesh.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    }
  }
}

void RequirePositive(double value, const char* what, const char* shape) {
  if (!(value > 0) || !std::isfinite(value)) {
    throw std::invalid_argument(std::string("MakeMesh: expected a positive ") + what + " for a " + shape + ", got " +
                                std::to_string(value));
  }
}

}  // namespace

TriangleMesh MakeMesh(const Geometry& geometry, const MeshResolution& resolution) {
  if (resolution.slices < 3 || resolution.stacks < 2 || resolution.stacks % 2 != 0) {
    throw std::invalid_argument("MakeMesh: expected slices >= 3 and an even stacks >= 2, got " +
                                std::to_string(resolution.slices) + " and " + std::to_string(resolution.stacks));
  }
  TriangleMesh mesh;
  switch (geometry.type) {
    case Geometry::Type::kBox:
      for (int i = 0; i < 3; ++i) RequirePositive(geometry.box_size_m[i], "edge length", "box");
      AddBox(geometry.box_size_m, mesh);
      break;
    case Geometry::Type::kSphere:
      RequirePositive(geometry.radius_m, "radius", "sphere");
      Lathe(RoundedRings(geometry.radius_m, 0.0, resolution.stacks), resolution.slices, mesh);
      break;
    case Geometry::Type::kCylinder: {
      const double r = geometry.radius_m, z = geometry.length_m / 2;
      RequirePositive(r, "radius", "cylinder");
      RequirePositive(geometry.length_m, "length", "cylinder");
      Lathe({{0, z, 0, 1, false},
             {r, z, 0, 1, true},  // top cap
             {r, z, 1, 0, false},
             {r, -z, 1, 0, true},  // side
             {r, -z, 0, -1, false},
             {0, -z, 0, -1, true}},  // bottom cap
            resolution.slices, mesh);
      break;
    }
    case Geometry::Type::kCapsule:
      RequirePositive(geometry.radius_m, "radius", "capsule");
      if (!(geometry.length_m >= 0)) {
        throw std::invalid_argument("MakeMesh: expected a capsule length >= 0, got " +
                                    std::to_string(geometry.length_m));
      }
      Lathe(RoundedRings(geometry.radius_m, geometry.length_m, resolution.stacks), resolution.slices, mesh);
      break;
    case Geometry::Type::kMesh:
      throw std::invalid_argument("MakeMesh: mesh geometry ('" + geometry.mesh_file +
                                  "') is not supported by the renderer; use a box, sphere, "
                                  "cylinder or capsule");
  }
  return mesh;
}

MeshResolution ResolutionForRadius(double radius_px, double max_error_px) {
  static constexpr int kSlices[] = {8, 12, 16, 24, 32, 48, 64};
  for (int slices : kSlices) {
    if (radius_px * (1.0 - std::cos(M_PI / slices)) <= max_error_px) return {slices, slices / 2};
  }
  return {64, 32};
}

GpuMeshCache::~GpuMeshCache() { Clear(); }

void GpuMeshCache::Clear() {
  const internal::GlApi& gl = internal::Gl();
  for (auto& [key, entry] : entries_) {
    gl.glDeleteVertexArrays(1, &entry.handle.vertex_array);
    gl.glDeleteBuffers(1, &entry.vertex_buffer);
    gl.glDeleteBuffers(1, &entry.index_buffer);
  }
  entries_.clear();
}

GpuMeshCache::Handle GpuMeshCache::Get(const Geometry& geometry, const MeshResolution& resolution) {
  // Only the parameters that matter for the type, so that stray fields don't split entries.
  const MeshResolution& r = resolution;
  Key key{static_cast<int>(geometry.type), 0, 0, 0, 0, 0};
  switch (geometry.type) {
    case Geometry::Type::kBox:
      key = {0, geometry.box_size_m.x(), geometry.box_size_m.y(), geometry.box_size_m.z(), 0, 0};
      break;
    case Geometry::Type::kSphere:
      key = {1, geometry.radius_m, 0, 0, r.slices, r.stacks};
      break;
    case Geometry::Type::kCylinder:
      key = {2, geometry.radius_m, geometry.length_m, 0, r.slices, r.stacks};
      break;
    case Geometry::Type::kCapsule:
      key = {3, geometry.radius_m, geometry.length_m, 0, r.slices, r.stacks};
      break;
    case Geometry::Type::kMesh:
      break;  // MakeMesh throws
  }
  if (auto it = entries_.find(key); it != entries_.end()) return it->second.handle;

  const TriangleMesh mesh = MakeMesh(geometry, resolution);
  const internal::GlApi& gl = internal::Gl();
  Entry entry;
  gl.glGenVertexArrays(1, &entry.handle.vertex_array);
  gl.glGenBuffers(1, &entry.vertex_buffer);
  gl.glGenBuffers(1, &entry.index_buffer);
  gl.glBindVertexArray(entry.handle.vertex_array);
  gl.glBindBuffer(GL_ARRAY_BUFFER, entry.vertex_buffer);
  gl.glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.vertices.size() * sizeof(float)), mesh.vertices.data(),
                  GL_STATIC_DRAW);
  gl.glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, entry.index_buffer);  // recorded in the VAO
  gl.glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(uint32_t)),
                  mesh.indices.data(), GL_STATIC_DRAW);
  constexpr GLsizei kStride = TriangleMesh::kFloatsPerVertex * sizeof(float);
  gl.glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, kStride, nullptr);
  gl.glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, kStride, reinterpret_cast<const void*>(3 * sizeof(float)));
  gl.glEnableVertexAttribArray(0);
  gl.glEnableVertexAttribArray(1);
  gl.glBindVertexArray(0);
  entry.handle.index_count = static_cast<int32_t>(mesh.indices.size());
  entries_.emplace(key, entry);
  return entry.handle;
}

}  // namespace tts::render
