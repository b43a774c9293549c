#include "harness/render/renderer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "common/vision/camera_model.h"

namespace tts::render {
namespace {

using robots::Geometry;

robots::Intrinsics MakeK(int w, int h, double f, double cx, double cy) {
  robots::Intrinsics K;
  K.width = w;
  K.height = h;
  K.fx = K.fy = f;
  K.cx = cx;
  K.cy = cy;
  return K;
}

RenderShape Box(const Eigen::Vector3d& size, const Eigen::Isometry3d& pose, uint16_t id) {
  RenderShape s;
  s.geometry.type = Geometry::Type::kBox;
  s.geometry.box_size_m = size;
  s.world_T_shape = pose;
  s.id = id;
  return s;
}

RenderShape Round(Geometry::Type type, double radius, double length, const Eigen::Isometry3d& pose, uint16_t id) {
  RenderShape s;
  s.geometry.type = type;
  s.geometry.radius_m = radius;
  s.geometry.length_m = length;
  s.world_T_shape = pose;
  s.id = id;
  return s;
}

Eigen::Isometry3d Pose(const Eigen::Vector3d& t, const Eigen::Matrix3d& R = Eigen::Matrix3d::Identity()) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R;
  T.translation() = t;
  return T;
}

Eigen::Matrix3d Rot(double angle_rad, const Eigen::Vector3d& axis) {
  return Eigen::AngleAxisd(angle_rad, axis.normalized()).toRotationMatrix();
}

uint16_t IdAt(const robots::CameraFrame& f, const Eigen::Vector2d& uv) {
  const auto px = vision::PixelOf(f.K, uv);
  EXPECT_TRUE(px.has_value()) << "(" << uv.transpose() << ") is outside the image";
  return px ? f.segmentation.at(px->x(), px->y()) : uint16_t{0xffff};
}

float DepthAt(const robots::CameraFrame& f, const Eigen::Vector2d& uv) {
  const auto px = vision::PixelOf(f.K, uv);
  EXPECT_TRUE(px.has_value()) << "(" << uv.transpose() << ") is outside the image";
  return px ? f.depth_m.at(px->x(), px->y()) : -1.0f;
}

// Camera-frame depth at the centre of pixel px of the ray meeting a plane (point, normal).
double PlaneDepthAtPixel(const Camera& c, const Eigen::Vector2i& px, const Eigen::Vector3d& point,
                         const Eigen::Vector3d& normal) {
  const Eigen::Vector3d eye = c.world_T_cam.translation();
  const Eigen::Vector3d ray = vision::Unproject(c.K, c.world_T_cam, px.cast<double>().array() + 0.5, 1.0) - eye;
  return vision::Depth(c.world_T_cam, eye + ray * normal.dot(point - eye) / normal.dot(ray));
}

// The same for the near side of a sphere.
double SphereDepthAtPixel(const Camera& c, const Eigen::Vector2i& px, const Eigen::Vector3d& centre, double radius) {
  const Eigen::Vector3d eye = c.world_T_cam.translation();
  const Eigen::Vector3d d =
      (vision::Unproject(c.K, c.world_T_cam, px.cast<double>().array() + 0.5, 1.0) - eye).normalized();
  const Eigen::Vector3d m = eye - centre;
  const double b = m.dot(d), disc = b * b - (m.squaredNorm() - radius * radius);
  EXPECT_GT(disc, 0.0) << "the ray misses the sphere";
  return vision::Depth(c.world_T_cam, eye + d * (-b - std::sqrt(std::max(disc, 0.0))));
}

// Facets fine enough that curved surfaces are within a fraction of a millimetre here.
RendererConfig FineTessellation() {
  RendererConfig config;
  config.max_tessellation_error_px = 0.05;
  return config;
}

// (a) Metric depth of a known box from a tilted camera.
TEST(Renderer, DepthOfBoxTopFaceIsMetric) {
  const robots::Intrinsics K = MakeK(320, 240, 300.0, 160.0, 120.0);
  Camera camera{K, vision::LookAt({0.5, 0.4, 0.9}, {0.1, -0.05, 0.05}), 0.05, 5.0};
  const Eigen::Isometry3d world_T_box = Pose({0.1, -0.05, 0.05}, Rot(0.35, Eigen::Vector3d::UnitZ()));
  Renderer renderer(320, 240);
  const robots::CameraFrame frame = renderer.Render(camera, {Box({0.4, 0.3, 0.1}, world_T_box, 7)}, false);
  ASSERT_EQ(frame.depth_m.width, 320);
  ASSERT_EQ(frame.depth_m.height, 240);
  EXPECT_TRUE(frame.segmentation.empty());

  const Eigen::Vector3d top_centre = world_T_box * Eigen::Vector3d(0, 0, 0.05);
  const Eigen::Vector2d uv = vision::Project(K, camera.world_T_cam, top_centre);
  EXPECT_NEAR(DepthAt(frame, uv), vision::Depth(camera.world_T_cam, top_centre), 0.002);

  // Tighter: at the pixel centre the depth is that of the ray through it meeting the top face.
  const Eigen::Vector2i px = vision::PixelOf(K, uv).value();
  EXPECT_NEAR(frame.depth_m.at(px.x(), px.y()), PlaneDepthAtPixel(camera, px, top_centre, world_T_box.linear().col(2)),
              1e-4);

  // Nothing behind the box: the corners are background.
  EXPECT_EQ(frame.depth_m.at(0, 0), 0.0f);
  EXPECT_EQ(frame.depth_m.at(319, 239), 0.0f);
}

// (b) Ids of four kinds of shape, their extents along their axes, occlusion, background.
TEST(Renderer, SegmentationGivesEachShapeItsId) {
  const robots::Intrinsics K = MakeK(320, 320, 400.0, 160.0, 160.0);
  Camera camera{K, vision::LookAt({0.0, 0.0, 2.0}, {0.0, 0.0, 0.0}, Eigen::Vector3d::UnitY()), 0.1, 5.0};
  const Eigen::Isometry3d box_pose = Pose({-0.35, 0.3, 0.05}, Rot(0.4, Eigen::Vector3d::UnitZ()));
  const Eigen::Isometry3d sphere_pose = Pose({0.35, 0.3, 0.08});
  // Cylinder and capsule lie down, their z axes along world x and along a diagonal.
  const Eigen::Isometry3d cylinder_pose = Pose({-0.3, -0.35, 0.04}, Rot(M_PI / 2, Eigen::Vector3d::UnitY()));
  const Eigen::Isometry3d capsule_pose = Pose({0.3, -0.3, 0.03}, Rot(M_PI / 2, Eigen::Vector3d(1, 1, 0)));
  const Eigen::Isometry3d occluder_pose = Pose({-0.35, 0.3, 0.25});  // above the box
  const double cyl_r = 0.04, cyl_len = 0.3, cap_r = 0.03, cap_len = 0.2;
  const std::vector<RenderShape> shapes = {
      Box({0.25, 0.2, 0.1}, box_pose, 11),
      Round(Geometry::Type::kSphere, 0.08, 0, sphere_pose, 12),
      Round(Geometry::Type::kCylinder, cyl_r, cyl_len, cylinder_pose, 13),
      Round(Geometry::Type::kCapsule, cap_r, cap_len, capsule_pose, 14),
      Round(Geometry::Type::kSphere, 0.03, 0, occluder_pose, 15),
  };
  Renderer renderer(320, 320, FineTessellation());
  const robots::CameraFrame frame = renderer.Render(camera, shapes, true);
  ASSERT_EQ(frame.segmentation.width, 320);
  ASSERT_EQ(frame.segmentation.height, 320);
  const auto id_of = [&](const Eigen::Vector3d& p) { return IdAt(frame, vision::Project(K, camera.world_T_cam, p)); };

  EXPECT_EQ(id_of(sphere_pose.translation()), 12);
  EXPECT_EQ(id_of(cylinder_pose.translation()), 13);
  EXPECT_EQ(id_of(capsule_pose.translation()), 14);
  EXPECT_EQ(id_of(occluder_pose.translation()), 15);  // in front of the box
  EXPECT_EQ(id_of(box_pose * Eigen::Vector3d(0.1, 0.0, 0.0)), 11);
  // Lengths along the shape's z: the cylinder ends at length/2, the capsule's caps add r.
  EXPECT_EQ(id_of(cylinder_pose * Eigen::Vector3d(0, 0, 0.45 * cyl_len)), 13);
  EXPECT_EQ(id_of(cylinder_pose * Eigen::Vector3d(0, 0, 0.5 * cyl_len + 0.02)), 0);
  EXPECT_EQ(id_of(capsule_pose * Eigen::Vector3d(0, 0, 0.5 * cap_len + 0.6 * cap_r)), 14);
  EXPECT_EQ(id_of(capsule_pose * Eigen::Vector3d(0, 0, 0.5 * cap_len + 1.5 * cap_r)), 0);
  EXPECT_EQ(id_of(Eigen::Vector3d(0, 0, 0)), 0);
  EXPECT_EQ(frame.segmentation.at(0, 0), 0);
  EXPECT_EQ(frame.segmentation.at(319, 319), 0);

  // Only the ids drawn appear, and background pixels have zero depth.
  std::map<uint16_t, int> counts;
  for (int v = 0; v < 320; ++v) {
    for (int u = 0; u < 320; ++u) {
      const uint16_t id = frame.segmentation.at(u, v);
      ++counts[id];
      EXPECT_EQ(id == 0, frame.depth_m.at(u, v) == 0.0f) << u << "," << v;
    }
  }
  EXPECT_EQ(counts.size(), 6u);
  for (uint16_t id = 11; id <= 15; ++id) EXPECT_GT(counts[id], 50) << id;

  // The sphere seen from above, at the pixel of its centre.
  const Eigen::Vector2i sphere_px =
      vision::PixelOf(K, vision::Project(K, camera.world_T_cam, sphere_pose.translation())).value();
  EXPECT_NEAR(frame.depth_m.at(sphere_px.x(), sphere_px.y()),
              SphereDepthAtPixel(camera, sphere_px, sphere_pose.translation(), 0.08), 0.001);
}

// (c) Off-centre principal point: small spheres appear where vision::Project() puts them.
TEST(Renderer, OffCentrePrincipalPointMatchesProject) {
  const robots::Intrinsics K = MakeK(200, 150, 180.0, 62.3, 101.7);
  Camera camera{K, vision::LookAt({0.2, -1.0, 0.6}, {0.0, 0.0, 0.3}), 0.05, 5.0};
  const std::vector<Eigen::Vector3d> centres = {{0.0, 0.0, 0.3}, {0.25, 0.1, 0.45}, {-0.2, 0.2, 0.1}, {0.1, -0.3, 0.2}};
  std::vector<RenderShape> shapes;
  for (size_t i = 0; i < centres.size(); ++i) {
    shapes.push_back(Round(Geometry::Type::kSphere, 0.012, 0, Pose(centres[i]), uint16_t(i + 1)));
  }
  Renderer renderer(200, 150);
  const robots::CameraFrame frame = renderer.Render(camera, shapes, true);
  for (size_t i = 0; i < centres.size(); ++i) {
    const Eigen::Vector2d uv = vision::Project(K, camera.world_T_cam, centres[i]);
    EXPECT_EQ(IdAt(frame, uv), i + 1);
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    int n = 0;
    for (int v = 0; v < 150; ++v) {
      for (int u = 0; u < 200; ++u) {
        if (frame.segmentation.at(u, v) == i + 1) {
          sum += Eigen::Vector2d(u + 0.5, v + 0.5);
          ++n;
        }
      }
    }
    ASSERT_GT(n, 4) << "sphere " << i;
    EXPECT_LT((sum / n - uv).norm(), 1.0) << "sphere " << i << " at " << uv.transpose();
  }
}

// (c') Pixel centres are at integer + 0.5: an edge at u = 100.3 covers pixel 100 (centre
// 100.5) but not 99; at 100.7 it covers 101 but not 100. Same for rows.
TEST(Renderer, EdgesFollowThePixelCentreConvention) {
  const robots::Intrinsics K = MakeK(200, 150, 150.0, 130.4, 90.1);
  const Camera camera{K, Eigen::Isometry3d::Identity(), 0.05, 5.0};  // world = camera frame
  Renderer renderer(200, 150);
  for (double frac : {0.3, 0.7}) {
    const double u_edge = 100 + frac, v_edge = 60 + frac;
    const double x0 = (u_edge - K.cx) / K.fx, y0 = (v_edge - K.cy) / K.fy;  // at z = 1
    // A plate from (x0, y0) to (x0 + 1, y0 + 1) whose front face is at z = 1.
    const RenderShape plate = Box({1.0, 1.0, 0.05}, Pose({x0 + 0.5, y0 + 0.5, 1.025}), 5);
    const robots::CameraFrame frame = renderer.Render(camera, {plate}, true);
    const int first = frac < 0.5 ? 100 : 101;
    EXPECT_EQ(frame.segmentation.at(first, 120), 5) << frac;
    EXPECT_EQ(frame.segmentation.at(first - 1, 120), 0) << frac;
    EXPECT_EQ(frame.segmentation.at(150, first - 40), 5) << frac;
    EXPECT_EQ(frame.segmentation.at(150, first - 41), 0) << frac;
    EXPECT_NEAR(frame.depth_m.at(150, 120), 1.0, 1e-5);
  }
}

// (d) Two renderers of different sizes, each with its own context, used alternately.
TEST(Renderer, TwoRenderersAlternate) {
  const robots::Intrinsics Ka = MakeK(96, 64, 80.0, 48.0, 32.0);
  const robots::Intrinsics Kb = MakeK(160, 120, 150.0, 70.0, 66.0);
  const Camera ca{Ka, vision::LookAt({0.2, -1.0, 0.3}, {0.0, 0.0, 0.0}), 0.05, 5.0};
  const Camera cb{Kb, vision::LookAt({1.2, 0.3, 0.5}, {0.0, 0.0, 0.1}), 0.05, 5.0};
  const std::vector<RenderShape> sa = {Box({0.3, 0.3, 0.3}, Pose({0, 0, 0}), 3)};
  const Eigen::Vector3d ball(0, 0, 0.1);
  const std::vector<RenderShape> sb = {Round(Geometry::Type::kSphere, 0.15, 0, Pose(ball), 9)};
  Renderer a(96, 64);
  Renderer b(160, 120, FineTessellation());
  // At the pixel of each object's centre: its id, and the depth of the box's front face
  // (y = -0.15) or of the sphere (within its tessellation error).
  const Eigen::Vector2i pa = vision::PixelOf(Ka, vision::Project(Ka, ca.world_T_cam, {0, 0, 0})).value();
  const Eigen::Vector2i pb = vision::PixelOf(Kb, vision::Project(Kb, cb.world_T_cam, ball)).value();
  const double depth_a = PlaneDepthAtPixel(ca, pa, {0, -0.15, 0}, {0, -1, 0});
  const double depth_b = SphereDepthAtPixel(cb, pb, ball, 0.15);
  const auto check = [](const robots::CameraFrame& f, const Eigen::Vector2i& px, uint16_t id, double expected_depth,
                        double tolerance) {
    ASSERT_EQ(f.rgb.width, f.K.width);
    ASSERT_EQ(f.segmentation.width, f.K.width);
    EXPECT_EQ(f.segmentation.at(px.x(), px.y()), id);
    EXPECT_NEAR(f.depth_m.at(px.x(), px.y()), expected_depth, tolerance);
    EXPECT_EQ(f.segmentation.at(0, 0), 0);
  };
  robots::CameraFrame first_a, first_b;
  for (int round = 0; round < 3; ++round) {
    const robots::CameraFrame fa = a.Render(ca, sa, true);
    const robots::CameraFrame fb = b.Render(cb, sb, true);
    check(fa, pa, 3, depth_a, 1e-4);
    check(fb, pb, 9, depth_b, 0.002);
    if (round == 0) {
      first_a = fa;
      first_b = fb;
      // A renderer made and dropped in between must not disturb the others.
      Renderer c(32, 32);
      c.Render(Camera{MakeK(32, 32, 30, 16, 16), ca.world_T_cam}, sa, true);
    } else {
      EXPECT_EQ(fa.rgb.data, first_a.rgb.data);
      EXPECT_EQ(fa.depth_m.data, first_a.depth_m.data);
      EXPECT_EQ(fb.segmentation.data, first_b.segmentation.data);
      EXPECT_EQ(fb.depth_m.data, first_b.depth_m.data);
    }
  }
}

// (e) Shading: a lit red sphere is red and not flat; the background has the set colour.
TEST(Renderer, RgbIsShadedAndColoured) {
  const robots::Intrinsics K = MakeK(160, 120, 200.0, 80.0, 60.0);
  const Camera camera{K, vision::LookAt({0.8, -0.6, 0.7}, {0.0, 0.0, 0.1}), 0.05, 5.0};
  RenderShape sphere = Round(Geometry::Type::kSphere, 0.2, 0, Pose({0, 0, 0.1}), 1);
  sphere.rgba = {0.9, 0.1, 0.1, 1.0};
  Renderer renderer(160, 120);
  const robots::CameraFrame frame = renderer.Render(camera, {sphere}, true);
  double sum[3] = {0, 0, 0}, sum_sq = 0;
  int n = 0, lo = 255, hi = 0;
  for (int v = 0; v < 120; ++v) {
    for (int u = 0; u < 160; ++u) {
      if (frame.segmentation.at(u, v) != 1) continue;
      for (int c = 0; c < 3; ++c) sum[c] += frame.rgb.at(u, v, c);
      const int r = frame.rgb.at(u, v, 0);
      sum_sq += double(r) * r;
      lo = std::min(lo, r);
      hi = std::max(hi, r);
      ++n;
    }
  }
  ASSERT_GT(n, 1000);
  const double mean_r = sum[0] / n, mean_g = sum[1] / n, mean_b = sum[2] / n;
  EXPECT_GT(mean_r, 80.0);
  EXPECT_GT(mean_r, 2.5 * mean_g);
  EXPECT_GT(mean_r, 2.5 * mean_b);
  EXPECT_GT(std::sqrt(sum_sq / n - mean_r * mean_r), 10.0);  // shading varies over the sphere
  EXPECT_GT(hi - lo, 60);
  const Eigen::Vector3d bg = renderer.config().background_rgb * 255.0;
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(frame.rgb.at(0, 0, c), bg[c], 1.0);
}

// The documented depth bound of the default tessellation on a sphere that faces the camera.
TEST(Renderer, DefaultTessellationKeepsCurvedDepthWithinItsBound) {
  const robots::Intrinsics K = MakeK(320, 240, 280.0, 160.0, 120.0);
  const Camera camera{K, vision::LookAt({0.9, -0.7, 0.8}, {0.0, 0.0, 0.1}), 0.05, 5.0};
  const Eigen::Vector3d centre(0, 0, 0.1);
  const double r = 0.12;
  Renderer renderer(320, 240);
  const robots::CameraFrame frame =
      renderer.Render(camera, {Round(Geometry::Type::kSphere, r, 0, Pose(centre), 1)}, true);
  const Eigen::Vector3d eye = camera.world_T_cam.translation();
  int checked = 0;
  double worst_px = 0;
  for (int v = 0; v < 240; ++v) {
    for (int u = 0; u < 320; ++u) {
      if (frame.segmentation.at(u, v) != 1) continue;
      const double z = SphereDepthAtPixel(camera, {u, v}, centre, r);
      const Eigen::Vector3d hit = vision::Unproject(K, camera.world_T_cam, {u + 0.5, v + 0.5}, z);
      // Only where the surface faces the camera; along grazing rays any facet error grows.
      if ((hit - centre).normalized().dot((eye - hit).normalized()) < 0.5) continue;
      const double footprint_m = z / K.fx;
      worst_px = std::max(worst_px, std::abs(frame.depth_m.at(u, v) - z) / footprint_m);
      ++checked;
    }
  }
  EXPECT_GT(checked, 1000);
  EXPECT_LE(worst_px, 2.0 * renderer.config().max_tessellation_error_px);
  EXPECT_GT(worst_px, 0.0);  // it is tessellated, not exact
}

TEST(Renderer, RenderIntoReusesTheFrameAndAgrees) {
  const robots::Intrinsics K = MakeK(64, 48, 60.0, 32.0, 24.0);
  const Camera camera{K, vision::LookAt({0.6, 0.6, 0.6}, {0, 0, 0}), 0.05, 5.0};
  const std::vector<RenderShape> shapes = {Box({0.2, 0.2, 0.2}, Pose({0, 0, 0}), 4)};
  Renderer renderer(64, 48);
  const robots::CameraFrame expected = renderer.Render(camera, shapes, true);
  robots::CameraFrame frame;
  frame.name = "third_person";
  renderer.RenderInto(camera, shapes, true, frame);
  EXPECT_EQ(frame.name, "third_person");
  EXPECT_EQ(frame.rgb.data, expected.rgb.data);
  EXPECT_EQ(frame.depth_m.data, expected.depth_m.data);
  EXPECT_EQ(frame.segmentation.data, expected.segmentation.data);
  EXPECT_TRUE(frame.world_T_cam.isApprox(camera.world_T_cam));
  renderer.RenderInto(camera, shapes, false, frame);
  EXPECT_TRUE(frame.segmentation.empty());
  EXPECT_EQ(frame.depth_m.data, expected.depth_m.data);
}

TEST(Renderer, RejectsMismatchedCameraAndMeshGeometry) {
  Renderer renderer(64, 48);
  const Camera wrong_size{MakeK(640, 480, 500, 320, 240)};
  EXPECT_THROW(renderer.Render(wrong_size, {}), std::invalid_argument);
  const Camera camera{MakeK(64, 48, 60, 32, 24), Eigen::Isometry3d::Identity(), 1.0, 0.5};
  EXPECT_THROW(renderer.Render(camera, {}), std::invalid_argument);  // near > far
  RenderShape mesh;
  mesh.geometry.type = Geometry::Type::kMesh;
  const Camera good{MakeK(64, 48, 60, 32, 24)};
  EXPECT_THROW(renderer.Render(good, {mesh}), std::invalid_argument);
  EXPECT_NO_THROW(renderer.Render(good, {}));  // still usable after the errors
}

}  // namespace
}  // namespace tts::render
