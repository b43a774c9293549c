#include "harness/cli/robot_command.h"

#include <iostream>
#include <memory>

#include "common/config/data_path.h"
#include "harness/cli/cli_support.h"
#include "robots/kinematics/inverse_kinematics.h"
#include "robots/urdf_parser.h"

namespace tts::cli {
namespace {

struct RobotArgs {
  std::string urdf = "robots/franka_panda/panda.urdf";
  std::string base = "panda_link0";
  std::string tip = "panda_tcp";
  std::string joints;
  std::string pose;
  std::string seed_joints;
};

robots::KinematicChain LoadChain(const RobotArgs& a) {
  const std::string path = config::ResolveInputPath(a.urdf);
  RequireFile(path, "--urdf");
  const robots::RobotDescription robot = robots::LoadUrdfFile(path);
  try {
    return robots::KinematicChain(robot, a.base, a.tip);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
}

std::string PoseJson(const Eigen::Isometry3d& pose, const Eigen::VectorXd& q) {
  const Eigen::Quaterniond quat(pose.linear());
  const Eigen::Vector3d p = pose.translation();
  return "{\"position\":" + JsonArray({p.x(), p.y(), p.z()}) +
         ",\"quaternion\":" + JsonArray({quat.w(), quat.x(), quat.y(), quat.z()}) +
         ",\"joints\":" + JsonArray(std::vector<double>(q.data(), q.data() + q.size())) + "}";
}

void AddChainOptions(CLI::App* cmd, RobotArgs* a) {
  cmd->add_option("--urdf", a->urdf, "robot URDF (a path, or relative to the data root)")->capture_default_str();
  cmd->add_option("--base", a->base, "base link of the chain")->capture_default_str();
  cmd->add_option("--tip", a->tip, "tip link of the chain")->capture_default_str();
}

}  // namespace

void AddRobotCommand(CLI::App& app) {
  auto args = std::make_shared<RobotArgs>();
  CLI::App* robot = app.add_subcommand(
      "robot", "Robot kinematics (forward, inverse; TCP in the base frame) and, with libfranka, scripted moves");
  robot->require_subcommand(1);

  CLI::App* fk =
      robot->add_subcommand("fk", "TCP pose of joint values; prints JSON {position, quaternion [w,x,y,z], joints}");
  fk->add_option("--joints", args->joints, "q1,...,q7 in rad")->required();
  AddChainOptions(fk, args.get());
  fk->callback([args] {
    const robots::KinematicChain chain = LoadChain(*args);
    const std::vector<double> q = ParseNumberList(args->joints, chain.num_joints(), "--joints");
    const Eigen::VectorXd qv = Eigen::Map<const Eigen::VectorXd>(q.data(), q.size());
    if (!chain.WithinLimits(qv)) std::cerr << "tts robot fk: warning: the joints are outside the robot's limits\n";
    std::cout << PoseJson(chain.FK(qv), qv) << "\n";
  });

  CLI::App* ik = robot->add_subcommand("ik", "Joint values for a TCP pose; prints JSON, exit 1 if unreachable");
  ik->add_option("--pose", args->pose, "x,y,z,qw,qx,qy,qz (m; unit quaternion)")->required();
  ik->add_option("--seed-joints", args->seed_joints, "q1,...,q7 to start from (default: the ready pose)");
  AddChainOptions(ik, args.get());
  ik->callback([args] {
    const robots::KinematicChain chain = LoadChain(*args);
    const std::vector<double> v = ParseNumberList(args->pose, 7, "--pose");
    const Eigen::Quaterniond quat(v[3], v[4], v[5], v[6]);
    if (std::abs(quat.norm() - 1.0) > 1e-3)
      throw UsageError("--pose: the quaternion (qw,qx,qy,qz) must have unit length, it has " +
                       std::to_string(quat.norm()));
    Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
    target.translation() << v[0], v[1], v[2];
    target.linear() = quat.normalized().toRotationMatrix();
    const robots::InverseKinematics solver(chain);
    Eigen::VectorXd seed = solver.options().rest_q;
    if (!args->seed_joints.empty()) {
      const std::vector<double> s = ParseNumberList(args->seed_joints, chain.num_joints(), "--seed-joints");
      seed = Eigen::Map<const Eigen::VectorXd>(s.data(), s.size());
    }
    const robots::IkResult r = solver.Solve(target, seed, /*seed=*/0);
    if (!r.success) {
      throw std::runtime_error("robot ik: no solution within the joint limits (the best was " +
                               std::to_string(r.position_error_m * 1000) + " mm and " +
                               std::to_string(r.orientation_error_rad) + " rad off after " +
                               std::to_string(r.attempts) + " attempts)");
    }
    std::cout << PoseJson(chain.FK(r.q), r.q) << "\n";
  });
}

}  // namespace tts::cli
