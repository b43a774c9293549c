#include "controllers/expert/scene_geometry.h"

#include <algorithm>
#include <cmath>

#include "controllers/expert/arm_model.h"

namespace tts::controllers::expert {
namespace {

Eigen::Vector3d HalfExtents(const robots::Geometry& g) {
  switch (g.type) {
    case robots::Geometry::Type::kBox:
      return g.box_size_m / 2;
    case robots::Geometry::Type::kSphere:
      return Eigen::Vector3d::Constant(g.radius_m);
    case robots::Geometry::Type::kCylinder:
      return {g.radius_m, g.radius_m, g.length_m / 2};
    case robots::Geometry::Type::kCapsule:
      return {g.radius_m, g.radius_m, g.length_m / 2 + g.radius_m};
    default:
      return Eigen::Vector3d::Constant(0.02);
  }
}

}  // namespace

Box3 WorldBox(const ObjectTruth& object) {
  const Eigen::Vector3d extent = object.world_T_object.linear().cwiseAbs() * HalfExtents(object.geometry);
  const Eigen::Vector3d c = object.world_T_object.translation();
  return {c - extent, c + extent};
}

Footprint HorizontalFootprint(const ObjectTruth& object) {
  const Eigen::Matrix3d R = object.world_T_object.linear();
  const Eigen::Vector3d half = HalfExtents(object.geometry);
  const robots::Geometry::Type type = object.geometry.type;
  Footprint f;
  if (type == robots::Geometry::Type::kSphere) {
    f.length_m = f.width_m = 2 * half.x();
    return f;
  }
  // Local axes lying flattest; the most vertical one is "up".
  int up = 0;
  for (int k = 1; k < 3; ++k)
    if (std::abs(R(2, k)) > std::abs(R(2, up))) up = k;
  int a = (up + 1) % 3, b = (up + 2) % 3;
  if (half[a] < half[b]) std::swap(a, b);
  Eigen::Vector2d axis = R.col(a).head<2>();
  if (axis.norm() < 1e-6) axis = Eigen::Vector2d::UnitX();
  f.axis = axis.normalized();
  f.length_m = 2 * half[a];
  f.width_m = 2 * half[b];
  return f;
}

std::optional<Grasp> TopDownGrasp(const ObjectTruth& object, double max_width_m, double preferred_yaw_rad) {
  const Footprint f = HorizontalFootprint(object);
  Grasp g;
  Eigen::Vector2d close;  // the direction the pads close along
  if (f.width_m <= max_width_m) {
    close = Eigen::Vector2d(-f.axis.y(), f.axis.x());
    g.width_m = f.width_m;
  } else if (f.length_m <= max_width_m) {
    close = f.axis;
    g.width_m = f.length_m;
  } else {
    return std::nullopt;
  }
  // TopDownPose closes along (-sin yaw, cos yaw).
  double yaw = std::atan2(-close.x(), close.y());
  auto half_turn = [](double a) {  // into (-pi/2, pi/2]
    a = WrapAngle(a);
    if (a > M_PI / 2) a -= M_PI;
    if (a <= -M_PI / 2) a += M_PI;
    return a;
  };
  double offset = half_turn(yaw - preferred_yaw_rad);
  if (f.length_m - f.width_m < 0.005 && std::abs(half_turn(offset + M_PI / 2)) < std::abs(offset))
    offset = half_turn(offset + M_PI / 2);
  yaw = WrapAngle(preferred_yaw_rad + offset);
  g.yaw_rad = yaw;
  g.world_R_tcp = TopDownPose(Eigen::Vector3d::Zero(), yaw).linear();
  {
    // The object's most vertical axis, signed upward; tilt the grasp with it (up to 0.5 rad).
    const Eigen::Matrix3d R = object.world_T_object.linear();
    int up = 0;
    for (int k = 1; k < 3; ++k)
      if (std::abs(R(2, k)) > std::abs(R(2, up))) up = k;
    Eigen::Vector3d axis = R.col(up) * (R(2, up) < 0 ? -1.0 : 1.0);
    const double tilt = std::acos(std::clamp(axis.z(), -1.0, 1.0));
    if (object.geometry.type == robots::Geometry::Type::kBox && tilt > 0.03 && tilt < 0.5)
      g.world_R_tcp =
          Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis).toRotationMatrix() * g.world_R_tcp;
  }
  const Box3 box = WorldBox(object);
  g.tcp_world = object.world_T_object.translation();
  // Pads reach 11 mm below the TCP: keep them 3 mm off whatever the object stands on; grasp
  // tall objects 3.5 cm below their top.
  g.tcp_world.z() = std::max({box.centre().z(), box.max.z() - 0.035, box.min.z() + 0.014});
  g.tcp_world.z() = std::min(g.tcp_world.z(), box.max.z() - 0.005);
  return g;
}

Eigen::Isometry3d Grasp::Pose() const {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = world_R_tcp;
  pose.translation() = tcp_world;
  return pose;
}

const ObjectTruth* FindObject(const std::vector<ObjectTruth>& objects, const std::string& name) {
  for (const ObjectTruth& o : objects)
    if (o.name == name) return &o;
  return nullptr;
}

bool HasTriplet(const std::vector<Triplet>& triplets, const Triplet& t) {
  return std::find(triplets.begin(), triplets.end(), t) != triplets.end();
}

}  // namespace tts::controllers::expert
