// End to end through real libfranka over real sockets on 127.0.0.1: the franka backend behind
// the safety layer, streaming a scripted TCP motion at 15 Hz to three poses, against the FCI
// emulator moving the simulated Panda. Each pose is reached within 1 mm (measured on the
// simulated arm, not on what libfranka reports), with no libfranka exception and no reflex;
// the tracking error and lost packets are printed. Then an adversarial stream (NaN, under the
// table, jumps) through the same path leaves the arm within its limits without a reflex.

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

}  // namespace
}  // namespace tts::robots
