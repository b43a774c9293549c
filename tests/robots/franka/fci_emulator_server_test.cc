// The FCI emulator's robot service against real libfranka over real sockets on 127.0.0.1:
// franka::Robot connects (Connect with the research-interface version of the headers) and
// reads the simulated Panda; a smooth joint-position motion through franka::Robot::control
// moves the simulated arm there; a discontinuous one ends as a reflex that libfranka reports
// as a ControlException; a robot with another interface version is refused by libfranka; the
// gripper service answers franka::Gripper.
// libfranka always connects to port 1337, so all cases share one test (one process).

#include "robots/franka/fci_emulator_server.h"

#include <array>
#include <cmath>
#include <iostream>

#include <franka/exception.h>
#include <franka/gripper.h>
#include <franka/robot.h>
#include <gtest/gtest.h>

#include "tests/support/emulated_sim_arm.h"

namespace tts::robots {
namespace {

TEST(FciEmulatorServer, LibfrankaConnectsMovesTheSimulatedArmAndMeetsReflexesAndVersions) {
  testing::EmulatedSimArm arm;
  Vector7d q0 = arm.Read().q;
  q0[0] = 0.3;  // off the ready pose, so the state is not a default
  arm.Reset(q0);
  const RobotState truth = arm.Read();
  {
    FciEmulatorServer emulator(&arm, PandaSafetyLimits());
    ASSERT_EQ(emulator.port(), 1337);
    franka::Robot robot("127.0.0.1", franka::RealtimeConfig::kIgnore);
    EXPECT_EQ(robot.serverVersion(), FciEmulatorServer::BuiltVersion());
    const franka::RobotState s = robot.readOnce();
    for (int i = 0; i < 7; ++i) EXPECT_NEAR(s.q[i], truth.q[i], 1e-4) << "joint " << i;
    const Eigen::Map<const Eigen::Matrix4d> o_t_ee(s.O_T_EE.data());
    EXPECT_LT((o_t_ee - truth.base_T_tcp.matrix()).cwiseAbs().maxCoeff(), 1e-4);
    EXPECT_EQ(s.robot_mode, franka::RobotMode::kIdle);

    // A smooth motion of joints 1 and 4 (cosine profile, 2 s), as libfranka's examples do.
    robot.setCollisionBehavior({{20, 20, 18, 18, 16, 14, 12}}, {{20, 20, 18, 18, 16, 14, 12}},
                               {{20, 20, 18, 18, 16, 14, 12}}, {{20, 20, 18, 18, 16, 14, 12}},
                               {{20, 20, 20, 25, 25, 25}}, {{20, 20, 20, 25, 25, 25}}, {{20, 20, 20, 25, 25, 25}},
                               {{20, 20, 20, 25, 25, 25}});
    std::array<double, 7> start{};
    double t = 0;
    const double delta = 0.25, duration = 2.0;
    auto smooth = [&](const franka::RobotState& state, franka::Duration period) -> franka::JointPositions {
      if (t == 0) start = state.q_d;
      t += period.toSec();
      const double f = 0.5 * (1 - std::cos(M_PI * std::min(t / duration, 1.0)));
      std::array<double, 7> q = start;
      q[0] += delta * f;
      q[3] += delta * f;
      franka::JointPositions out(q);
      if (t >= duration) return franka::MotionFinished(out);
      return out;
    };
    try {
      // libfranka's rate limiter and low-pass filter start from the q_d of the latest state,
      // which is one command stale whenever this non-real-time machine answers a state late;
      // the profile is smooth by itself, so both are off (docs/hardware.md).
      robot.control(smooth, franka::ControllerMode::kJointImpedance, /*limit_rate=*/false, franka::kMaxCutoffFrequency);
    } catch (const franka::Exception& e) {
      FAIL() << e.what() << "; the emulator says: " << emulator.stats().last_reflex;
    }
    // Settle, then the simulated arm is where libfranka was told to go.
    for (int k = 0; k < 300; ++k) robot.readOnce();
    const RobotState after = arm.Read();
    EXPECT_NEAR(after.q[0], q0[0] + delta, 2e-3);
    EXPECT_NEAR(after.q[3], q0[3] + delta, 2e-3);
    const FciEmulatorStats stats = emulator.stats();
    EXPECT_EQ(stats.reflexes, 0) << stats.last_reflex;
    EXPECT_GT(stats.commands_received, 1500u);
    std::cout << "smooth motion: " << stats.commands_received << " commands, " << stats.commands_missed << " lost\n";

    // A step of 0.05 rad in one millisecond (50 rad/s): a reflex, which libfranka throws as a
    // ControlException. Its own rate limiter and filter are off so that the step reaches the robot.
    bool first = true;
    std::array<double, 7> hold{};
    EXPECT_THROW(robot.control(
                     [&](const franka::RobotState& state, franka::Duration) -> franka::JointPositions {
                       if (first) hold = state.q_d;
                       std::array<double, 7> q = hold;
                       if (!first) q[1] += 0.05;
                       first = false;
                       return franka::JointPositions(q);
                     },
                     franka::ControllerMode::kJointImpedance, /*limit_rate=*/false, franka::kMaxCutoffFrequency),
                 franka::ControlException);
    EXPECT_EQ(emulator.stats().reflexes, 1);
    EXPECT_NE(emulator.stats().last_reflex.find("joint 2"), std::string::npos) << emulator.stats().last_reflex;
    EXPECT_EQ(robot.readOnce().robot_mode, franka::RobotMode::kReflex);
    robot.automaticErrorRecovery();
    EXPECT_EQ(robot.readOnce().robot_mode, franka::RobotMode::kIdle);

    // The gripper service (port 1338): franka::Gripper's blocking calls on the simulated hand.
    franka::Gripper gripper("127.0.0.1");
    EXPECT_EQ(gripper.serverVersion(), FciEmulatorServer::BuiltGripperVersion());
    EXPECT_NEAR(gripper.readOnce().width, 0.08, 1e-3);
    EXPECT_NEAR(gripper.readOnce().max_width, 0.08, 1e-9);
    EXPECT_TRUE(gripper.move(0.05, 0.1));
    EXPECT_NEAR(gripper.readOnce().width, 0.05, 2e-3);
    EXPECT_FALSE(gripper.grasp(0.03, 0.05, 20, 0.005, 0.005));  // closes on air: not grasped
    EXPECT_FALSE(gripper.readOnce().is_grasped);
    EXPECT_TRUE(gripper.homing());
    EXPECT_NEAR(gripper.readOnce().width, 0.08, 2e-3);
    EXPECT_THROW(gripper.move(0.5, 0.1), franka::CommandException);  // wider than the hand
    EXPECT_GE(emulator.stats().gripper_commands, 4u);
  }
  {
    FciEmulatorOptions o;
    o.version_override = FciEmulatorServer::BuiltVersion() + 1;
    FciEmulatorServer emulator(&arm, PandaSafetyLimits(), o);
    EXPECT_THROW(franka::Robot("127.0.0.1", franka::RealtimeConfig::kIgnore), franka::IncompatibleVersionException);
  }
}

}  // namespace
}  // namespace tts::robots
