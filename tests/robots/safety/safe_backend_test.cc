// The safety layer on adversarial command streams in simulation (steps, NaN, targets under
// the table or outside the workspace box, jumps, a stalled controller, a random mixture): at
// every physics step the measured arm stays within its limits, and every clip or refusal is
// an event.

#include "robots/safety/safe_backend.h"

#include <cmath>
#include <limits>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "tests/support/servoed_world.h"

namespace tts::robots {
namespace {

constexpr double kPeriod = 1.0 / 15.0;

// The arm in the default world behind the safety layer, with the measured state checked at
// every physics step.
struct SafeRig {
  testing::ServoedWorld rig;
  SafetyLimits limits = PandaSafetyLimits();
  SafeBackend safe{&rig.backend, rig.backend.ik(), limits, kPeriod};
  double min_tcp_z = std::numeric_limits<double>::infinity();
  Eigen::Vector3d tcp_min = Eigen::Vector3d::Constant(1e9), tcp_max = Eigen::Vector3d::Constant(-1e9);
  double peak_tcp_speed = 0;
  Vector7d peak_dq = Vector7d::Zero();
  Vector7d q_min = Vector7d::Constant(1e9), q_max = Vector7d::Constant(-1e9);
  bool all_finite = true;

  // One control period of physics.
  void Period() {
    const double dt = rig.world.config().physics.time_step_s;
    for (int k = 0; k < static_cast<int>(std::lround(kPeriod / dt)); ++k) {
      const Eigen::Vector3d before = rig.backend.ReadState().base_T_tcp.translation();
      rig.world.Step();
      const RobotState s = rig.backend.ReadState();
      const Eigen::Vector3d p = s.base_T_tcp.translation();
      all_finite = all_finite && s.q.allFinite() && s.dq.allFinite() && p.allFinite();
      min_tcp_z = std::min(min_tcp_z, p.z());
      tcp_min = tcp_min.cwiseMin(p);
      tcp_max = tcp_max.cwiseMax(p);
      peak_tcp_speed = std::max(peak_tcp_speed, (p - before).norm() / dt);
      peak_dq = peak_dq.cwiseMax(s.dq.cwiseAbs());
      q_min = q_min.cwiseMin(s.q);
      q_max = q_max.cwiseMax(s.q);
    }
    safe.Watchdog();
  }
  Eigen::Isometry3d Tcp() const { return rig.backend.ReadState().base_T_tcp; }
  int Count(const std::vector<SafetyEvent>& events, const std::string& kind) const {
    int n = 0;
    for (const SafetyEvent& e : events) n += e.kind == kind;
    return n;
  }
  // The invariants every adversarial stream must keep.
  void ExpectWithinLimits() const {
    EXPECT_TRUE(all_finite);
    EXPECT_GE(min_tcp_z, limits.table_z_m) << "the TCP went under the table plane";
    // Servo tracking overshoots a clipped target by millimetres at most.
    EXPECT_TRUE((tcp_min.array() >= limits.workspace_min.array() - 0.01).all()) << tcp_min.transpose();
    EXPECT_TRUE((tcp_max.array() <= limits.workspace_max.array() + 0.01).all()) << tcp_max.transpose();
    EXPECT_TRUE((q_min.array() >= limits.q_lower.array() - 1e-3).all()) << q_min.transpose();
    EXPECT_TRUE((q_max.array() <= limits.q_upper.array() + 1e-3).all()) << q_max.transpose();
    EXPECT_TRUE((peak_dq.array() <= 1.1 * limits.max_velocity.array()).all()) << peak_dq.transpose();
  }
};

TEST(SafeBackend, NonFiniteTargetsAreRefusedAndTheArmHolds) {
  SafeRig r;
  const Eigen::Isometry3d start = r.Tcp();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int k = 0; k < 10; ++k) {
    Eigen::Isometry3d bad = start;
    bad.translation()[k % 3] = k % 2 ? nan : std::numeric_limits<double>::infinity();
    EXPECT_FALSE(r.safe.CommandTcp(bad));
    Vector7d q = r.rig.backend.ReadState().q;
    q[k % 7] = nan;
    r.safe.CommandJoints(q);
    r.safe.GripperMove(nan, 0.1);
    r.Period();
  }
  const std::vector<SafetyEvent> events = r.safe.TakeEvents();
  EXPECT_EQ(r.Count(events, "refused_non_finite"), 30);
  r.ExpectWithinLimits();
  EXPECT_LT((r.Tcp().translation() - start.translation()).norm(), 2e-3);
}

TEST(SafeBackend, TargetsUnderTheTableAreClippedToTheKeepOut) {
  SafeRig r;
  Eigen::Isometry3d target = r.Tcp();
  // A descent that goes on well under the table top.
  for (int k = 0; k < 60; ++k) {
    target.translation().z() = std::max(-0.3, target.translation().z() - 0.05);
    r.safe.CommandTcp(target);
    r.Period();
  }
  const std::vector<SafetyEvent> events = r.safe.TakeEvents();
  EXPECT_GT(r.Count(events, "clipped_table"), 0);
  r.ExpectWithinLimits();
  // It did go down to the keep-out, not stop early.
  EXPECT_LT(r.Tcp().translation().z(), r.limits.table_z_m + r.limits.table_clearance_m + 2e-3);
}

TEST(SafeBackend, TargetsOutsideTheBoxAreClippedIntoIt) {
  SafeRig r;
  Eigen::Isometry3d target = r.Tcp();
  for (int k = 0; k < 90; ++k) {
    target.translation() += Eigen::Vector3d(0.04, 0.05, 0.03);  // toward x, y, z beyond the box
    r.safe.CommandTcp(target);
    r.Period();
    // Stay near the clipped target so the stream is not refused as a jump.
    target = r.Tcp();
  }
  const std::vector<SafetyEvent> events = r.safe.TakeEvents();
  r.ExpectWithinLimits();
  EXPECT_GT(r.Count(events, "clipped_workspace") + r.Count(events, "clipped_tcp_speed"), 0);
}

TEST(SafeBackend, JumpsAreRefusedAndStepsAreRateLimited) {
  SafeRig r;
  const Eigen::Isometry3d start = r.Tcp();
  Eigen::Isometry3d far = start;
  far.translation().x() += 0.5;  // beyond max_jump in one command
  EXPECT_FALSE(r.safe.CommandTcp(far));
  Eigen::Isometry3d turned = start;
  turned.linear() = turned.linear() * Eigen::AngleAxisd(2.5, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_FALSE(r.safe.CommandTcp(turned));
  std::vector<SafetyEvent> events = r.safe.TakeEvents();
  EXPECT_EQ(r.Count(events, "refused_jump"), 2);

  // A step within max_jump but faster than max_speed for one period: clipped, then followed.
  Eigen::Isometry3d step = start;
  step.translation().y() += 0.2;
  for (int k = 0; k < 10; ++k) {
    EXPECT_TRUE(r.safe.CommandTcp(step));
    r.Period();
  }
  events = r.safe.TakeEvents();
  EXPECT_GE(r.Count(events, "clipped_tcp_speed"), 2);  // 0.2 m at 1 m/s takes 3 periods
  EXPECT_LT((r.Tcp().translation() - step.translation()).norm(), 2e-3);
  r.ExpectWithinLimits();
}

TEST(SafeBackend, JointTargetsAreKeptInsideTheMargins) {
  SafeRig r;
  Vector7d beyond = r.rig.backend.ReadState().q;
  beyond[6] = 3.5;  // joint 7's upper limit is 2.8973; turning the wrist keeps the TCP in place
  for (int k = 0; k < 60; ++k) {
    r.safe.CommandJoints(beyond);
    r.Period();
  }
  const std::vector<SafetyEvent> events = r.safe.TakeEvents();
  EXPECT_GT(r.Count(events, "clipped_joint_margin"), 0);
  r.ExpectWithinLimits();
  EXPECT_NEAR(r.rig.backend.ReadState().q[6], r.limits.q_upper[6] - r.limits.q_margin_rad, 5e-3);
}

TEST(SafeBackend, JointTargetsThatPutTheTcpUnderTheTableOrOutsideTheBoxAreRefused) {
  SafeRig r;
  const Vector7d start = r.rig.backend.ReadState().q;
  // Shoulder forward, step by step (each within the velocity budget), until the TCP would dive.
  Vector7d q = start;
  for (int k = 0; k < 40; ++k) {
    q[1] = std::min(q[1] + 0.1, 1.7);
    q[3] = std::min(q[3] + 0.05, -0.1);
    r.safe.CommandJoints(q);
    r.Period();
  }
  const std::vector<SafetyEvent> events = r.safe.TakeEvents();
  EXPECT_GT(r.Count(events, "refused_table") + r.Count(events, "refused_workspace"), 0);
  r.ExpectWithinLimits();
}

TEST(SafeBackend, AStalledControllerIsStoppedByTheWatchdog) {
  SafeRig r;
  Eigen::Isometry3d target = r.Tcp();
  for (int k = 0; k < 3; ++k) {
    target.translation().y() += 0.06;
    ASSERT_TRUE(r.safe.CommandTcp(target));
    r.Period();
  }
  ASSERT_GT(r.rig.backend.ReadState().dq.norm(), 0.1);  // moving
  // Silence: nothing for N periods, the stop in the period after.
  for (int k = 0; k < r.limits.watchdog_missed_periods - 1; ++k) r.Period();
  EXPECT_EQ(r.Count(r.safe.TakeEvents(), "watchdog_stop"), 0);
  EXPECT_FALSE(r.safe.stopped());
  r.Period();
  r.Period();
  EXPECT_EQ(r.Count(r.safe.TakeEvents(), "watchdog_stop"), 1);
  EXPECT_TRUE(r.safe.stopped());
  for (int k = 0; k < 8; ++k) r.Period();
  EXPECT_EQ(r.Count(r.safe.TakeEvents(), "watchdog_stop"), 0);  // once, not every period
  EXPECT_LT(r.rig.backend.ReadState().dq.norm(), 1e-2);         // at rest
  // A stale target is at most one period's motion away: the arm stopped near it.
  EXPECT_LT((r.Tcp().translation() - target.translation()).norm(), r.limits.max_tcp_speed_mps * kPeriod);
  // The next command takes over again.
  EXPECT_TRUE(r.safe.CommandTcp(r.Tcp()));
  EXPECT_FALSE(r.safe.stopped());
  r.ExpectWithinLimits();
}

TEST(SafeBackend, ARandomAdversarialStreamNeverLeavesTheLimits) {
  SafeRig r;
  std::mt19937_64 rng(2024);
  std::uniform_int_distribution<int> kind(0, 5);
  std::normal_distribution<double> noise(0.0, 1.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int k = 0; k < 300; ++k) {
    Eigen::Isometry3d target = r.Tcp();
    switch (kind(rng)) {
      case 0:  // a small plausible move
        target.translation() += 0.03 * Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
        break;
      case 1:  // deep under the table
        target.translation().z() = -0.5;
        break;
      case 2:  // far outside the box
        target.translation() += 2.0 * Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
        break;
      case 3:  // NaN
        target.translation().x() = nan;
        break;
      case 4:  // a large rotation
        target.linear() = target.linear() * Eigen::AngleAxisd(noise(rng), Eigen::Vector3d::UnitX()).toRotationMatrix();
        break;
      case 5:  // silence: no command this period
        r.Period();
        continue;
    }
    r.safe.CommandTcp(target);
    r.safe.CheckState();
    r.Period();
  }
  r.ExpectWithinLimits();
  EXPECT_FALSE(r.safe.TakeEvents().empty());
}

}  // namespace
}  // namespace tts::robots
