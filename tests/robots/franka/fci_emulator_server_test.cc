// The FCI emulator's beginning against real libfranka over real sockets on 127.0.0.1:
// franka::Robot connects (Connect handshake, research-interface version of the headers), and
// readOnce() returns the simulated Panda's joints and TCP pose from the 1 kHz UDP state stream;
// a robot with another interface version is refused by libfranka itself.

#include "robots/franka/fci_emulator_server.h"

#include <mutex>

#include <franka/exception.h>
#include <franka/robot.h>
#include <gtest/gtest.h>

#include "tests/support/servoed_world.h"

namespace tts::robots {
namespace {

TEST(FciEmulatorServer, LibfrankaConnectsAndReadsTheSimulatedArmThenRefusesAnotherVersion) {
  // The simulated Panda, moved off its ready pose so the state is not a default.
  testing::ServoedWorld rig;
  Vector7d q = rig.backend.ReadState().q;
  q[0] = 0.3;
  q[3] = -2.0;
  rig.backend.Reset(q, 0.08);
  std::mutex mutex;
  auto state = [&] {
    std::lock_guard<std::mutex> lock(mutex);
    return rig.backend.ReadState();
  };
  const RobotState truth = state();
  {
    FciEmulatorServer emulator(state);
    ASSERT_EQ(emulator.port(), 1337);
    franka::Robot robot("127.0.0.1", franka::RealtimeConfig::kIgnore);
    EXPECT_EQ(robot.serverVersion(), FciEmulatorServer::BuiltVersion());
    const franka::RobotState s = robot.readOnce();
    for (int i = 0; i < 7; ++i) EXPECT_NEAR(s.q[i], truth.q[i], 1e-12) << "joint " << i;
    const Eigen::Map<const Eigen::Matrix4d> o_t_ee(s.O_T_EE.data());
    EXPECT_LT((o_t_ee - truth.base_T_tcp.matrix()).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_EQ(s.robot_mode, franka::RobotMode::kIdle);
    // The stream goes on at about 1 kHz: later reads carry later messages.
    const uint64_t first = robot.readOnce().time.toMSec();
    const uint64_t later = robot.readOnce().time.toMSec();
    EXPECT_GE(later, first);
    EXPECT_GT(emulator.messages_sent(), 0u);
  }
  {
    FciEmulatorOptions o;
    o.version_override = FciEmulatorServer::BuiltVersion() + 1;
    FciEmulatorServer emulator(state, o);
    EXPECT_THROW(franka::Robot("127.0.0.1", franka::RealtimeConfig::kIgnore), franka::IncompatibleVersionException);
  }
}

}  // namespace
}  // namespace tts::robots
