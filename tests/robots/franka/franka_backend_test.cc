// End to end through real libfranka over real sockets on 127.0.0.1: the franka backend behind
// the safety layer, streaming a scripted TCP motion at 15 Hz to three poses, against the FCI
// emulator moving the simulated Panda. Each pose is reached within 1 mm (measured on the
// simulated arm, not on what libfranka reports), with no libfranka exception and no reflex;
// the tracking error and lost packets are printed. Then an adversarial stream (NaN, under the
// table, jumps) through the same path leaves the arm within its limits without a reflex. And
// the gripper through franka::Gripper and the emulator's gripper service: a 4 cm cube grasped
// by friction and lifted with the hand; a move stopped halfway; a command replacing a running
// one.

#include "robots/franka/franka_backend.h"

#include <chrono>
#include <iostream>
#include <limits>
#include <thread>

#include <gtest/gtest.h>

#include "common/config/data_path.h"
#include "robots/franka/fci_emulator_server.h"
#include "robots/safety/safe_backend.h"
#include "robots/tcp_path.h"
#include "robots/urdf_parser.h"
#include "tests/support/emulated_sim_arm.h"

namespace tts::robots {
namespace {

constexpr double kRate = 15.0;

InverseKinematics PandaIk() {
  return InverseKinematics(KinematicChain(LoadUrdfFile(config::ResolveDataPath("robots/franka_panda/panda.urdf")),
                                          "panda_link0", "panda_tcp"));
}

FrankaBackendOptions EmulatorOptions() {
  FrankaBackendOptions o;
  o.robot_ip = "127.0.0.1";
  o.enforce_realtime = false;
  o.libfranka_rate_limit = false;
  o.libfranka_cutoff_hz = 1000.0;
  return o;
}

// Streams `path` through `backend` at 15 Hz of wall time; returns the largest distance between
// the commanded TCP and the simulated arm's TCP during the motion (m).
double Stream(const std::vector<Eigen::Isometry3d>& path, RobotBackend* backend, testing::EmulatedSimArm* arm) {
  double worst = 0;
  auto next = std::chrono::steady_clock::now();
  for (const Eigen::Isometry3d& p : path) {
    backend->CommandTcp(p);
    next += std::chrono::microseconds(static_cast<int64_t>(1e6 / kRate));
    std::this_thread::sleep_until(next);
    worst = std::max(worst, (arm->Read().base_T_tcp.translation() - p.translation()).norm());
  }
  return worst;
}

void WaitSettled(const FrankaBackend& franka) {
  for (int k = 0; k < 300 && !franka.Settled(); ++k) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // the simulated servo catches up
}

TEST(FrankaBackend, ReachesThreePosesThroughLibfrankaAndTheEmulatorWithin1mm) {
  testing::EmulatedSimArm arm;
  const SafetyLimits limits = PandaSafetyLimits();
  FciEmulatorServer emulator(&arm, limits);
  FrankaBackend franka(EmulatorOptions(), PandaIk(), limits);
  SafeBackend safe(&franka, PandaIk(), limits, 1.0 / kRate);

  const Eigen::Isometry3d start = arm.Read().base_T_tcp;
  std::vector<Eigen::Isometry3d> poses(3, start);
  poses[0].translation() += Eigen::Vector3d(0.10, 0.15, -0.15);
  poses[1].translation() += Eigen::Vector3d(0.15, -0.15, -0.25);
  poses[1].linear() = start.linear() * Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  poses[2].translation() += Eigen::Vector3d(-0.05, 0.0, 0.05);
  Eigen::Isometry3d from = start;
  for (size_t i = 0; i < poses.size(); ++i) {
    const double tracking = Stream(StraightTcpPath(from, poses[i], 0.2, 0.5, kRate), &safe, &arm);
    WaitSettled(franka);
    const Eigen::Isometry3d reached = arm.Read().base_T_tcp;
    const double error = (reached.translation() - poses[i].translation()).norm();
    const double angle = Eigen::AngleAxisd(reached.linear().transpose() * poses[i].linear()).angle();
    std::cout << "pose " << i + 1 << ": error " << error * 1e3 << " mm, " << angle << " rad; tracking error up to "
              << tracking * 1e3 << " mm\n";
    EXPECT_LT(error, 1e-3) << "pose " << i + 1;
    EXPECT_LT(angle, 0.01) << "pose " << i + 1;
    ASSERT_EQ(franka.error(), "");
    from = poses[i];
  }
  const FciEmulatorStats stats = emulator.stats();
  std::cout << "libfranka commands: " << stats.commands_received << " received, " << stats.commands_missed << " lost ("
            << 100.0 * stats.commands_missed / std::max<uint64_t>(1, stats.commands_received + stats.commands_missed)
            << "%); reflexes " << stats.reflexes << "\n";
  EXPECT_EQ(stats.reflexes, 0) << stats.last_reflex;
  EXPECT_TRUE(franka.running());
  EXPECT_TRUE(safe.TakeEvents().empty());
}

TEST(FrankaBackend, AnAdversarialStreamThroughTheSafetyLayerCausesNoReflex) {
  testing::EmulatedSimArm arm;
  const SafetyLimits limits = PandaSafetyLimits();
  FciEmulatorServer emulator(&arm, limits);
  FrankaBackend franka(EmulatorOptions(), PandaIk(), limits);
  SafeBackend safe(&franka, PandaIk(), limits, 1.0 / kRate);
  const Eigen::Isometry3d start = arm.Read().base_T_tcp;
  double min_z = 1e9;
  auto next = std::chrono::steady_clock::now();
  for (int k = 0; k < 45; ++k) {
    Eigen::Isometry3d target = start;
    if (k % 5 == 0)
      target.translation().x() = std::numeric_limits<double>::quiet_NaN();
    else if (k % 5 == 1)
      target.translation() += Eigen::Vector3d(0.6, 0, 0);  // a jump
    else
      target.translation().z() = -0.3;  // under the table
    safe.CommandTcp(target);
    next += std::chrono::microseconds(static_cast<int64_t>(1e6 / kRate));
    std::this_thread::sleep_until(next);
    min_z = std::min(min_z, arm.Read().base_T_tcp.translation().z());
  }
  WaitSettled(franka);
  min_z = std::min(min_z, arm.Read().base_T_tcp.translation().z());
  const std::vector<SafetyEvent> events = safe.TakeEvents();
  EXPECT_FALSE(events.empty());
  EXPECT_GE(min_z, limits.table_z_m);
  EXPECT_EQ(franka.error(), "");
  EXPECT_EQ(emulator.stats().reflexes, 0) << emulator.stats().last_reflex;
}

void WaitGripper(const RobotBackend& backend) {
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  for (int k = 0; k < 500 && backend.ReadState().gripper_busy; ++k)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  std::this_thread::sleep_for(std::chrono::milliseconds(50));  // the next gripper state (100 Hz)
}

TEST(FrankaBackend, GraspsAndLiftsACubeThroughFrankaGripperAndTheEmulator) {
  testing::EmulatedSimArm arm;
  world::ObjectSpec cube;
  cube.name = "cube";
  cube.geometry.type = Geometry::Type::kBox;
  cube.geometry.box_size_m.setConstant(0.04);
  cube.mass_kg = 0.1;
  cube.pose.translation() << 0.5, 0.0, 0.02;
  const int id = arm.AddObject(cube);
  const SafetyLimits limits = PandaSafetyLimits();
  FciEmulatorServer emulator(&arm, limits);
  FrankaBackend franka(EmulatorOptions(), PandaIk(), limits);
  SafeBackend safe(&franka, PandaIk(), limits, 1.0 / kRate);
  EXPECT_NEAR(safe.ReadState().gripper_width_m, 0.08, 1e-3);

  // Pointing down over the cube (the base is the world origin), then at its centre.
  Eigen::Isometry3d grasp = Eigen::Isometry3d::Identity();
  grasp.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  grasp.translation() = arm.ObjectPosition(id);
  Eigen::Isometry3d above = grasp, lifted = grasp;
  above.translation().z() += 0.12;
  lifted.translation().z() += 0.2;
  Stream(StraightTcpPath(arm.Read().base_T_tcp, above, 0.2, 0.5, kRate), &safe, &arm);
  Stream(StraightTcpPath(above, grasp, 0.1, 0.5, kRate), &safe, &arm);
  WaitSettled(franka);
  safe.GripperGrasp(0.04, 0.05, 40, 0.01, 0.01);
  WaitGripper(safe);
  RobotState s = safe.ReadState();
  std::cout << "grasp: width " << s.gripper_width_m * 1e3 << " mm, grasped " << s.grasp_detected << "\n";
  EXPECT_TRUE(s.grasp_detected);
  EXPECT_NEAR(s.gripper_width_m, 0.04, 0.005);
  Stream(StraightTcpPath(grasp, lifted, 0.1, 0.5, kRate), &safe, &arm);
  WaitSettled(franka);
  const double lift = arm.ObjectPosition(id).z() - cube.pose.translation().z();
  std::cout << "cube lifted " << lift * 1e3 << " mm of 200\n";
  EXPECT_GT(lift, 0.18);
  EXPECT_TRUE(safe.ReadState().grasp_detected);
  EXPECT_EQ(franka.gripper_error(), "");
  EXPECT_EQ(franka.error(), "");
  EXPECT_GE(emulator.stats().gripper_commands, 1u);

  // Release: a move opens the hand and the cube drops.
  safe.GripperMove(0.08, 0.1);
  WaitGripper(safe);
  EXPECT_NEAR(safe.ReadState().gripper_width_m, 0.08, 2e-3);
  EXPECT_FALSE(safe.ReadState().grasp_detected);
  EXPECT_EQ(franka.gripper_error(), "");
}

TEST(FrankaBackend, AGripperMoveIsStoppedOrReplacedWithoutAnError) {
  testing::EmulatedSimArm arm;
  const SafetyLimits limits = PandaSafetyLimits();
  FciEmulatorServer emulator(&arm, limits);
  FrankaBackend franka(EmulatorOptions(), PandaIk(), limits);
  // Closing at 2 cm/s takes 4 s; stopped after a moment it stays part-open.
  franka.GripperMove(0.0, 0.02);
  std::this_thread::sleep_for(std::chrono::milliseconds(600));
  EXPECT_TRUE(franka.ReadState().gripper_busy);
  franka.GripperStop();
  WaitGripper(franka);
  const double stopped_at = franka.ReadState().gripper_width_m;
  std::cout << "stopped at " << stopped_at * 1e3 << " mm\n";
  EXPECT_FALSE(franka.ReadState().gripper_busy);
  EXPECT_GT(stopped_at, 0.01);
  EXPECT_LT(stopped_at, 0.079);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_NEAR(franka.ReadState().gripper_width_m, stopped_at, 1e-3);
  // A command while one runs replaces it: the last one is where the fingers end.
  franka.GripperMove(0.0, 0.02);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  franka.GripperMove(0.06, 0.05);
  WaitGripper(franka);
  EXPECT_NEAR(franka.ReadState().gripper_width_m, 0.06, 2e-3);
  EXPECT_EQ(franka.gripper_error(), "");
  // A width the hand cannot reach is refused by the gripper: libfranka's CommandException.
  franka.GripperMove(0.2, 0.05);
  WaitGripper(franka);
  EXPECT_NE(franka.gripper_error(), "");
  EXPECT_EQ(franka.error(), "");
}

}  // namespace
}  // namespace tts::robots
