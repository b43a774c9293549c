// The human hand's backend: the closed form of its virtual joints, following a streamed TCP
// target, the ghost Panda it reports, its digits (the shared SimGripper), and objects moved by
// contact. Grasp-and-lift by friction is in tests/harness/world/grasp_test.cc.

#include "robots/sim/human_hand_backend.h"

#include <cmath>
#include <iostream>
#include <random>

#include <gtest/gtest.h>

#include "tests/support/servoed_world.h"

namespace tts::robots {
namespace {

using Vector6d = HumanHandBackend::Vector6d;

double AngleBetween(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

// Distance from p to the polyline through `points`.
double DistanceToPolyline(const Eigen::Vector3d& p, const std::vector<Eigen::Vector3d>& points) {
  double best = (p - points.front()).norm();
  for (size_t i = 1; i < points.size(); ++i) {
    const Eigen::Vector3d a = points[i - 1], ab = points[i] - a;
    const double s = ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
    best = std::min(best, (p - (a + s * ab)).norm());
  }
  return best;
}

TEST(HumanHandBackend, VirtualJointsInvertTheClosedFormWithoutJumps) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Vector6d near = Vector6d::Zero();
  for (int i = 0; i < 200; ++i) {
    Vector6d v;
    v << 0.5 * u(rng), 0.5 * u(rng), 0.5 * u(rng), 3 * u(rng), 1.4 * u(rng), 3 * u(rng);
    const Eigen::Isometry3d pose = HumanHandBackend::VirtualPose(v);
    const Vector6d back = HumanHandBackend::VirtualJoints(pose, near);
    EXPECT_LT((HumanHandBackend::VirtualPose(back).matrix() - pose.matrix()).cwiseAbs().maxCoeff(), 1e-9);
  }
  // A yaw sweep through ±π stays continuous (no 2π jump of the yaw joint).
  Vector6d prev = HumanHandBackend::VirtualJoints(HumanHandBackend::VirtualPose(Vector6d::Zero()), Vector6d::Zero());
  for (int k = 1; k <= 160; ++k) {
    Vector6d v = Vector6d::Zero();
    v[3] = 0.05 * k;
    const Vector6d j = HumanHandBackend::VirtualJoints(HumanHandBackend::VirtualPose(v), prev);
    EXPECT_LT((j - prev).cwiseAbs().maxCoeff(), 0.06) << "at yaw " << v[3];
    prev = j;
  }
  EXPECT_NEAR(prev[3], 8.0, 1e-9);
}

TEST(HumanHandBackend, StartsAtTheReadyPosesTcpWithTheGhostAtTheReadyPose) {
  testing::ServoedHandWorld rig;
  const RobotState s = rig.backend.ReadState();
  EXPECT_LT((s.q - Vector7d(PandaReadyPose())).norm(), 1e-12);
  const Eigen::Isometry3d ghost_tcp = rig.backend.ik().chain().FK(s.q);
  EXPECT_LT((s.base_T_tcp.translation() - ghost_tcp.translation()).norm(), 1e-9);
  EXPECT_LT(AngleBetween(s.base_T_tcp.linear(), ghost_tcp.linear()), 1e-9);
  EXPECT_NEAR(s.gripper_width_m, 0.08, 1e-9);
  // At rest it stays there (the motors hold it against gravity).
  rig.Simulate(1.0);
  const RobotState later = rig.backend.ReadState();
  EXPECT_LT((later.base_T_tcp.translation() - ghost_tcp.translation()).norm(), 5e-4);
  EXPECT_LT(later.dq.cwiseAbs().maxCoeff(), 1e-3);
  EXPECT_EQ(rig.world.HealthProblem(), "");
}

// A circle in a tilted plane at 0.3 m/s with the yaw turning, streamed at 15 Hz as the
// expert streams its targets: the TCP stays on the streamed path (it reaches each target
// when the next is due: one command period behind the stream) and ends on the last target.
TEST(HumanHandBackend, TcpFollowsAStreamedTargetWithinAFewMillimetres) {
  testing::ServoedHandWorld rig;
  const Eigen::Isometry3d start = rig.backend.ReadState().base_T_tcp;
  const double period = 1.0 / 15, radius = 0.1, speed = 0.3;
  const int ticks = static_cast<int>(std::ceil(2 * M_PI * radius / speed / period));
  const int steps = static_cast<int>(std::lround(period / rig.world.config().physics.time_step_s));
  std::vector<Eigen::Vector3d> stream{start.translation()};
  double path_error = 0, lag_error = 0, angle_error = 0;
  Eigen::Isometry3d previous = start, target = start;
  for (int k = 1; k <= ticks; ++k) {
    const double a = 2 * M_PI * k / ticks;
    previous = target;
    target = start;
    target.translation() += Eigen::Vector3d(radius * std::sin(a), radius * (1 - std::cos(a)), -0.05 * std::sin(a));
    target.linear() = Eigen::AngleAxisd(0.6 * std::sin(a), Eigen::Vector3d::UnitZ()) * start.linear();
    ASSERT_TRUE(rig.backend.CommandTcp(target));
    stream.push_back(target.translation());
    for (int i = 0; i < steps; ++i) {
      rig.world.Step();
      path_error = std::max(path_error, DistanceToPolyline(rig.backend.ReadState().base_T_tcp.translation(), stream));
    }
    // One period after a target came, the hand is on it (from the second on: the first, with
    // no rate known yet, is approached over max_command_period_s).
    if (k == 1) continue;
    const Eigen::Isometry3d reached = rig.backend.ReadState().base_T_tcp;
    lag_error = std::max(lag_error, (reached.translation() - target.translation()).norm());
    angle_error = std::max(angle_error, AngleBetween(reached.linear(), target.linear()));
  }
  rig.Simulate(0.3);
  const Eigen::Isometry3d end = rig.backend.ReadState().base_T_tcp;
  std::cout << "  streamed circle at " << speed << " m/s: max distance to the streamed path " << path_error * 1000
            << " mm, to each target one period after it came " << lag_error * 1000 << " mm / " << angle_error
            << " rad, final " << (end.translation() - target.translation()).norm() * 1000 << " mm\n";
  EXPECT_LT(path_error, 0.003);
  EXPECT_LT(lag_error, 0.003);
  EXPECT_LT(angle_error, 0.01);
  EXPECT_LT((end.translation() - target.translation()).norm(), 0.001);
  EXPECT_LT(AngleBetween(end.linear(), target.linear()), 0.005);
}

TEST(HumanHandBackend, ReportsAGhostPandaAtTheTargetAndItsVelocity) {
  testing::ServoedHandWorld rig;
  Eigen::Isometry3d target = rig.backend.ReadState().base_T_tcp;
  target.translation() += Eigen::Vector3d(0.15, -0.1, -0.2);
  target.rotate(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()));
  ASSERT_TRUE(rig.backend.CommandTcp(target));
  rig.Simulate(0.1);
  const RobotState moving = rig.backend.ReadState();
  EXPECT_LT((rig.backend.ik().chain().FK(moving.q).translation() - target.translation()).norm(), 1e-4);
  EXPECT_GT(moving.dq.cwiseAbs().maxCoeff(), 0.05) << "the hand moves, so does the ghost";
  rig.Simulate(1.0);
  const RobotState s = rig.backend.ReadState();
  EXPECT_LT((s.base_T_tcp.translation() - target.translation()).norm(), 0.001);
  EXPECT_LT(s.dq.cwiseAbs().maxCoeff(), 0.01);
  // CommandJoints moves the hand to the ghost's TCP of q.
  const Vector7d q = Vector7d(PandaReadyPose());
  rig.backend.CommandJoints(q);
  rig.Simulate(1.0);
  EXPECT_LT((rig.backend.ReadState().base_T_tcp.translation() - rig.backend.ik().chain().FK(q).translation()).norm(),
            0.001);
}

TEST(HumanHandBackend, UnreachableTcpCommandIsRefusedAndTheHandHolds) {
  testing::ServoedHandWorld rig;
  const RobotState before = rig.backend.ReadState();
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() << 2.0, 0, 0.3;
  EXPECT_FALSE(rig.backend.CommandTcp(far));
  rig.Simulate(1.0);
  const RobotState after = rig.backend.ReadState();
  EXPECT_LT((after.q - before.q).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((after.base_T_tcp.translation() - before.base_T_tcp.translation()).norm(), 5e-4);
}

TEST(HumanHandBackend, DigitsMoveToTheCommandedWidth) {
  testing::ServoedHandWorld rig;
  rig.backend.GripperMove(0.03, 0.1);
  EXPECT_TRUE(rig.backend.ReadState().gripper_busy);
  rig.Simulate(1.5);
  const RobotState s = rig.backend.ReadState();
  EXPECT_FALSE(s.gripper_busy);
  EXPECT_NEAR(s.gripper_width_m, 0.03, 0.001);
  EXPECT_FALSE(s.grasp_detected);
}

// A cube in the hand's way is pushed along by contact; the hand keeps to its path.
TEST(HumanHandBackend, PushesAnObjectInItsPathByContact) {
  testing::ServoedHandWorld rig;
  world::ObjectSpec cube;
  cube.name = "cube";
  cube.geometry.box_size_m = Eigen::Vector3d::Constant(0.04);
  cube.mass_kg = 0.1;
  cube.pose.translation() << 0.45, 0.0, 0.02;
  const int id = rig.world.AddObject(cube);
  rig.backend.GripperMove(0.0, 0.1);  // closed digits sweep like a paddle
  // Down beside the cube (TCP at its mid-height, 8 cm short of it in x), then through it.
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  pose.translation() << 0.37, 0.0, 0.025;
  const Eigen::Isometry3d start = rig.backend.ReadState().base_T_tcp;
  for (int k = 1; k <= 45; ++k) {
    Eigen::Isometry3d t = pose;
    t.translation() = start.translation() + (pose.translation() - start.translation()) * k / 45.0;
    t.linear() =
        Eigen::Quaterniond(start.linear()).slerp(k / 45.0, Eigen::Quaterniond(pose.linear())).toRotationMatrix();
    ASSERT_TRUE(rig.backend.CommandTcp(t));
    rig.Simulate(1.0 / 15);
  }
  rig.Simulate(0.5);
  const double x0 = rig.world.ObjectPose(id).translation().x();
  double worst = 0;
  for (int k = 1; k <= 30; ++k) {  // 15 cm along +x at 0.075 m/s
    Eigen::Isometry3d t = pose;
    t.translation().x() += 0.005 * k;
    ASSERT_TRUE(rig.backend.CommandTcp(t));
    rig.Simulate(1.0 / 15);
    worst = std::max(worst, (rig.backend.ReadState().base_T_tcp.translation() - t.translation()).norm());
  }
  rig.Simulate(0.5);
  const double moved = rig.world.ObjectPose(id).translation().x() - x0;
  std::cout << "  the cube moved " << moved * 1000 << " mm; the hand stayed within " << worst * 1000
            << " mm of its targets\n";
  EXPECT_GT(moved, 0.05) << "the cube was pushed";
  EXPECT_LT(worst, 0.01) << "the cube did not push the hand off its path (beyond the one-period lag)";
  EXPECT_EQ(rig.world.HealthProblem(), "");
}

}  // namespace
}  // namespace tts::robots
