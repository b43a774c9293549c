#include "harness/demo/pick_demo.h"

#include <cmath>
#include <sstream>

#include "robots/bullet/bullet_robot.h"

namespace tts::demo {
namespace {

class Script {
 public:
  Script(world::World* w, robots::RobotBackend* b, const PickOptions& o)
      : world_(w),
        backend_(b),
        options_(o),
        steps_per_tick_(
            std::max(1, static_cast<int>(std::lround(1.0 / (o.control_rate_hz * w->config().physics.time_step_s))))) {}

  // Advances one control period.
  void Tick() {
    for (int i = 0; i < steps_per_tick_; ++i) world_->Step();
  }
  void Wait(double seconds) {
    const double end = world_->time_s() + seconds;
    while (world_->time_s() < end) Tick();
  }
  // Straight line of the TCP to `target` at the configured speed, then settle.
  void MoveLinear(const Eigen::Isometry3d& target) {
    const Eigen::Isometry3d start = backend_->ReadState().base_T_tcp;
    const double distance = (target.translation() - start.translation()).norm();
    const double period = 1.0 / options_.control_rate_hz;
    const int ticks = std::max(1, static_cast<int>(std::ceil(distance / (options_.speed_mps * period))));
    const Eigen::Quaterniond q0(start.linear()), q1(target.linear());
    for (int k = 1; k <= ticks; ++k) {
      const double s = static_cast<double>(k) / ticks;
      Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
      pose.translation() = (1 - s) * start.translation() + s * target.translation();
      pose.linear() = q0.slerp(s, q1).toRotationMatrix();
      backend_->CommandTcp(pose);
      Tick();
    }
    Wait(0.5);
  }
  void WaitGripper(double timeout_s) {
    const double end = world_->time_s() + timeout_s;
    Tick();
    while (backend_->ReadState().gripper_busy && world_->time_s() < end) Tick();
  }
  Eigen::Isometry3d world_T_base() const { return world_->config().world_T_robot_base; }

 private:
  world::World* world_;
  robots::RobotBackend* backend_;
  PickOptions options_;
  int steps_per_tick_;
};

std::string Format(const Eigen::Vector3d& p) {
  std::ostringstream s;
  s.precision(3);
  s << std::fixed << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
  return s.str();
}

}  // namespace

PickReport RunPick(world::World* world, robots::RobotBackend* backend, int object, const PickOptions& options) {
  Script script(world, backend, options);
  PickReport report;
  auto phase = [&](const std::string& name, const std::string& detail) {
    report.phases.push_back({name, world->time_s(), detail});
  };
  const Eigen::Isometry3d base_T_world = script.world_T_base().inverse();
  const Eigen::Vector3d object_start = world->ObjectPose(object).translation();

  // Gripper pointing down (TCP z = world -z), fingers closing along the rotated world y.
  Eigen::Isometry3d grasp = Eigen::Isometry3d::Identity();
  grasp.linear() =
      (Eigen::AngleAxisd(options.yaw_rad, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  grasp.translation() = object_start;
  grasp = base_T_world * grasp;
  Eigen::Isometry3d above = grasp;
  above.translation().z() += options.approach_height_m;

  backend->GripperMove(0.08, 0.1);
  script.MoveLinear(above);
  phase("approach", "TCP above the object at " + Format(backend->ReadState().base_T_tcp.translation()));
  script.MoveLinear(grasp);
  phase("descend", "TCP at the grasp point " + Format(backend->ReadState().base_T_tcp.translation()));

  double width = options.expected_width_m;
  if (width < 0) {
    const robots::Geometry& g = world->object_spec(object).geometry;
    width = g.type == robots::Geometry::Type::kBox ? g.box_size_m.y() : 2 * g.radius_m;
  }
  backend->GripperGrasp(width, options.grasp_speed_mps, options.grasp_force_n, options.width_tolerance_m,
                        options.width_tolerance_m);
  script.WaitGripper(3.0);
  script.Wait(0.3);
  const robots::RobotState closed = backend->ReadState();
  report.width_after_grasp_m = closed.gripper_width_m;
  report.grasp_detected = closed.grasp_detected;
  phase("grasp", std::string(report.grasp_detected ? "holding" : "nothing grasped") + ", width " +
                     std::to_string(closed.gripper_width_m * 1000).substr(0, 5) + " mm");

  const int hand_link = world->robot().description().LinkIndex(world->config().hand_links.hand);
  const Eigen::Vector3d in_hand_start =
      world->robot().LinkPose(hand_link).inverse() * world->ObjectPose(object).translation();
  Eigen::Isometry3d lifted = grasp;
  lifted.translation().z() += options.lift_m;
  script.MoveLinear(lifted);
  report.object_lift_m = world->ObjectPose(object).translation().z() - object_start.z();
  phase("lift", "object at " + Format(world->ObjectPose(object).translation()));
  script.Wait(options.hold_s);
  const Eigen::Vector3d in_hand_end =
      world->robot().LinkPose(hand_link).inverse() * world->ObjectPose(object).translation();
  report.slip_m = (in_hand_end - in_hand_start).norm();
  report.object_lift_m = world->ObjectPose(object).translation().z() - object_start.z();
  report.lifted = report.object_lift_m > 0.9 * options.lift_m;
  phase("hold", "after " + std::to_string(options.hold_s).substr(0, 4) + " s the object is at " +
                    Format(world->ObjectPose(object).translation()) + ", slip " +
                    std::to_string(report.slip_m * 1000).substr(0, 5) + " mm");
  return report;
}

}  // namespace tts::demo
