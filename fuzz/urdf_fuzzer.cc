// libFuzzer target: URDF text -> RobotDescription (robots::ParseUrdf: urdfdom plus the
// project's checks), then a kinematic chain from the root to every link with FK and the
// Jacobian at q = 0, as `tts robot fk` and the world builder use a loaded robot. Refusals are
// robots::UrdfError (the loader) and std::invalid_argument (a chain the description cannot
// give); anything else is a finding.

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include <Eigen/Core>

#include "robots/kinematics/kinematic_chain.h"
#include "robots/urdf_parser.h"

namespace {

void WalkChains(const tts::robots::RobotDescription& robot) {
  const std::string& root = robot.links.front().name;
  for (const auto& link : robot.links) {
    try {
      const tts::robots::KinematicChain chain(robot, root, link.name);
      const Eigen::VectorXd q = Eigen::VectorXd::Zero(chain.num_joints());
      (void)chain.FK(q);
      tts::robots::Matrix6Xd jacobian;
      chain.Jacobian(q, &jacobian);
    } catch (const std::invalid_argument&) {
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string xml(reinterpret_cast<const char*>(data), size);
  try {
    const tts::robots::RobotDescription robot = tts::robots::ParseUrdf(xml, "fuzz.urdf");
    if (robot.links.empty()) __builtin_trap();  // the loader promises links[0] is the root
    WalkChains(robot);
  } catch (const tts::robots::UrdfError&) {
  }
  return 0;
}
