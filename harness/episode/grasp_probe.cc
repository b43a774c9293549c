#include "harness/episode/grasp_probe.h"

#include <cmath>
#include <limits>

#include "robots/bullet/bullet_robot.h"

namespace tts::episode {

nlohmann::ordered_json GraspStartFields(const world::World& world, double commanded_width_m) {
  const robots::BulletRobot& robot = world.robot();
  const Eigen::Isometry3d world_T_tcp = robot.LinkPose(robot.description().LinkIndex(world.config().hand_links.tcp));
  int nearest = -1;
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < world.num_objects(); ++i) {
    if (world.ObjectRemoved(i) || world.object_spec(i).mass_kg <= 0) continue;
    const double d = (world.ObjectPose(i).translation() - world_T_tcp.translation()).norm();
    if (d < best) best = d, nearest = i;
  }
  if (nearest < 0) return nlohmann::ordered_json::object();
  const Eigen::Isometry3d world_T_object = world.ObjectPose(nearest);
  const Eigen::Vector3d offset = world_T_tcp.inverse() * world_T_object.translation();
  // Yaw of the object's x axis seen in the TCP frame, folded by the quarter turn.
  const Eigen::Vector3d axis = world_T_tcp.linear().transpose() * world_T_object.linear().col(0);
  double yaw = std::atan2(axis.y(), axis.x()) * 180.0 / M_PI;
  yaw = std::remainder(yaw, 90.0);
  auto mm = [](double m) { return std::round(m * 10000.0) / 10.0; };
  return {{"object", world.object_spec(nearest).name},
          {"offset_mm", {mm(-offset.x()), mm(-offset.y()), mm(-offset.z())}},
          {"yaw_deg", std::round(yaw * 10.0) / 10.0},
          {"width_mm", mm(commanded_width_m)}};
}

}  // namespace tts::episode
