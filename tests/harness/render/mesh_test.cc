#include "harness/render/mesh.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <tuple>

namespace tts::render {
namespace {

using robots::Geometry;

Geometry MakeGeometry(Geometry::Type type, double radius, double length,
                      Eigen::Vector3d box = Eigen::Vector3d::Zero()) {
  Geometry g;
  g.type = type;
  g.radius_m = radius;
  g.length_m = length;
  g.box_size_m = box;
  return g;
}

Eigen::Vector3d Position(const TriangleMesh& m, uint32_t i) {
  return Eigen::Vector3d(m.vertices[6 * i], m.vertices[6 * i + 1], m.vertices[6 * i + 2]);
}
Eigen::Vector3d Normal(const TriangleMesh& m, uint32_t i) {
  return Eigen::Vector3d(m.vertices[6 * i + 3], m.vertices[6 * i + 4], m.vertices[6 * i + 5]);
}

// Surface area, and checks that hold for a closed convex mesh centred on the origin: unit
// vertex normals, triangles wound outward and agreeing with their vertex normals, and every
// edge (by position) used once in each direction.
double CheckClosedConvexMesh(const TriangleMesh& mesh) {
  EXPECT_GT(mesh.triangle_count(), 0u);
  EXPECT_EQ(mesh.indices.size() % 3, 0u);
  for (size_t i = 0; i < mesh.vertex_count(); ++i) {
    EXPECT_NEAR(Normal(mesh, i).norm(), 1.0, 1e-6);
  }
  using Point = std::tuple<long, long, long>;
  const auto key = [](const Eigen::Vector3d& p) {
    return Point(std::lround(p.x() * 1e6), std::lround(p.y() * 1e6), std::lround(p.z() * 1e6));
  };
  std::map<std::pair<Point, Point>, int> directed_edges;
  double area = 0.0;
  for (size_t t = 0; t < mesh.triangle_count(); ++t) {
    const uint32_t* idx = &mesh.indices[3 * t];
    const Eigen::Vector3d a = Position(mesh, idx[0]), b = Position(mesh, idx[1]), c = Position(mesh, idx[2]);
    const Eigen::Vector3d n = (b - a).cross(c - a);
    EXPECT_GT(n.norm(), 0.0) << "degenerate triangle " << t;
    area += n.norm() / 2;
    EXPECT_GT(n.dot((a + b + c) / 3), 0.0) << "triangle " << t << " faces inward";
    for (int k = 0; k < 3; ++k) {
      EXPECT_GT(n.normalized().dot(Normal(mesh, idx[k])), 0.5) << "triangle " << t;
      ++directed_edges[{key(Position(mesh, idx[k])), key(Position(mesh, idx[(k + 1) % 3]))}];
    }
  }
  for (const auto& [edge, count] : directed_edges) {
    EXPECT_EQ(count, 1);
    const auto reverse = directed_edges.find({edge.second, edge.first});
    EXPECT_TRUE(reverse != directed_edges.end() && reverse->second == 1) << "open edge";
  }
  return area;
}

TEST(Mesh, BoxIsExactAndClosed) {
  const Eigen::Vector3d size(0.3, 0.2, 0.1);
  const TriangleMesh mesh = MakeMesh(MakeGeometry(Geometry::Type::kBox, 0, 0, size));
  EXPECT_EQ(mesh.triangle_count(), 12u);
  for (size_t i = 0; i < mesh.vertex_count(); ++i) {
    const Eigen::Vector3d p = Position(mesh, i);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(std::abs(p[k]), size[k] / 2, 1e-7);
  }
  const double area = CheckClosedConvexMesh(mesh);
  EXPECT_NEAR(area, 2 * (0.3 * 0.2 + 0.2 * 0.1 + 0.3 * 0.1), 1e-6);
}

TEST(Mesh, SphereLiesOnItsSurface) {
  const double r = 0.07;
  const TriangleMesh mesh = MakeMesh(MakeGeometry(Geometry::Type::kSphere, r, 0));
  for (size_t i = 0; i < mesh.vertex_count(); ++i) {
    EXPECT_NEAR(Position(mesh, i).norm(), r, 1e-7);
    EXPECT_TRUE(Normal(mesh, i).isApprox(Position(mesh, i) / r, 1e-5));
  }
  EXPECT_NEAR(CheckClosedConvexMesh(mesh), 4 * M_PI * r * r, 0.02 * 4 * M_PI * r * r);
}

TEST(Mesh, CylinderRunsAlongZWithFlatCaps) {
  const double r = 0.04, length = 0.2;
  const TriangleMesh mesh = MakeMesh(MakeGeometry(Geometry::Type::kCylinder, r, length));
  for (size_t i = 0; i < mesh.vertex_count(); ++i) {
    const Eigen::Vector3d p = Position(mesh, i);
    const double rho = p.head<2>().norm();
    const bool on_cap = std::abs(std::abs(p.z()) - length / 2) < 1e-7 && rho <= r + 1e-7;
    const bool on_side = std::abs(rho - r) < 1e-7 && std::abs(p.z()) <= length / 2 + 1e-7;
    EXPECT_TRUE(on_cap || on_side) << p.transpose();
  }
  const double exact = 2 * M_PI * r * r + 2 * M_PI * r * length;
  EXPECT_NEAR(CheckClosedConvexMesh(mesh), exact, 0.02 * exact);
}

TEST(Mesh, CapsuleLengthExcludesTheCaps) {
  const double r = 0.03, length = 0.15;
  const TriangleMesh mesh = MakeMesh(MakeGeometry(Geometry::Type::kCapsule, r, length));
  double max_z = 0;
  for (size_t i = 0; i < mesh.vertex_count(); ++i) {
    const Eigen::Vector3d p = Position(mesh, i);
    // Distance to the axis segment from -length/2 to +length/2 is the radius.
    const double z = std::clamp(p.z(), -length / 2, length / 2);
    EXPECT_NEAR((p - Eigen::Vector3d(0, 0, z)).norm(), r, 1e-7);
    max_z = std::max(max_z, p.z());
  }
  EXPECT_NEAR(max_z, length / 2 + r, 1e-7);
  const double exact = 4 * M_PI * r * r + 2 * M_PI * r * length;
  EXPECT_NEAR(CheckClosedConvexMesh(mesh), exact, 0.02 * exact);
}

TEST(Mesh, ResolutionGrowsWithApparentSize) {
  // The outline error r (1 - cos(pi / slices)) must stay within the bound, with the
  // coarsest slices that achieve it.
  for (double radius_px : {0.5, 3.0, 10.0, 22.0, 80.0, 200.0}) {
    const MeshResolution r = ResolutionForRadius(radius_px, 0.5);
    EXPECT_EQ(r.stacks * 2, r.slices);
    EXPECT_LE(radius_px * (1 - std::cos(M_PI / r.slices)), 0.5) << radius_px;
    if (r.slices > 8) {
      const MeshResolution coarser = ResolutionForRadius(radius_px, 0.5 * 4);
      EXPECT_LT(coarser.slices, r.slices) << radius_px;
    }
  }
  EXPECT_EQ(ResolutionForRadius(1.0, 0.5).slices, 8);
  EXPECT_EQ(ResolutionForRadius(1e6, 0.5).slices, 64);  // capped
  EXPECT_LT(ResolutionForRadius(10.0, 0.5).slices, ResolutionForRadius(100.0, 0.5).slices);
}

TEST(Mesh, RejectsUnsupportedAndDegenerateGeometry) {
  Geometry mesh_geometry;
  mesh_geometry.type = Geometry::Type::kMesh;
  mesh_geometry.mesh_file = "link0.stl";
  EXPECT_THROW(MakeMesh(mesh_geometry), std::invalid_argument);
  EXPECT_THROW(MakeMesh(MakeGeometry(Geometry::Type::kSphere, 0.0, 0)), std::invalid_argument);
  EXPECT_THROW(MakeMesh(MakeGeometry(Geometry::Type::kCylinder, 0.1, 0.0)), std::invalid_argument);
  EXPECT_THROW(MakeMesh(MakeGeometry(Geometry::Type::kBox, 0, 0, {0.1, 0.0, 0.1})), std::invalid_argument);
  EXPECT_NO_THROW(MakeMesh(MakeGeometry(Geometry::Type::kCapsule, 0.1, 0.0)));
  EXPECT_THROW(MakeMesh(MakeGeometry(Geometry::Type::kSphere, 0.1, 0), {8, 5}), std::invalid_argument);
}

}  // namespace
}  // namespace tts::render
