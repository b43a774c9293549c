// Anchored waypoints: which anchor a label takes (nearest perceived top, x not while held, else
// the TCP), and that decoding a label gives the waypoint back.

#include "controllers/tts/policy/anchored_waypoint.h"

#include <cmath>

#include <gtest/gtest.h>

namespace tts::policy {
namespace {

// A top-down TCP at `p` with yaw `tcp_yaw`; x's top at `x` with its sides at `x_yaw`, y's at `y`.
struct Scene {
  Eigen::Isometry3d tcp = Eigen::Isometry3d::Identity();
  std::vector<float> objects = std::vector<float>(2 * kObjectFeatures, 0.0f);
  Scene(const Eigen::Vector3d& p, double tcp_yaw, const Eigen::Vector3d& x, double x_yaw, const Eigen::Vector3d& y) {
    tcp.linear() = TopDownRotation(tcp_yaw);
    tcp.translation() = p;
    for (int i = 0; i < 2; ++i) {
      float* f = &objects[static_cast<size_t>(i) * kObjectFeatures];
      const Eigen::Vector3d d = (i == 0 ? x : y) - p;
      f[0] = 1;
      for (int k = 0; k < 3; ++k) f[1 + k] = static_cast<float>(kPositionScale * d[k]);
    }
    objects[6] = static_cast<float>(x_yaw - tcp_yaw);
  }
};

PolicyAction TopDown(const Eigen::Vector3d& p, double yaw, double width) {
  PolicyAction a;
  a.base_T_tcp_target.translation() = p;
  a.base_T_tcp_target.linear() = TopDownRotation(yaw);
  a.gripper_width_m = width;
  return a;
}

double HalfTurnError(double a, double b) { return std::abs(std::remainder(a - b, M_PI)); }

const Eigen::Vector3d kX(0.5, 0.1, 0.03), kY(0.45, -0.2, 0.02);

TEST(AnchoredWaypoint, AGraspAboveXIsLabelledAgainstXAndDecodesBack) {
  const Scene s({0.4, 0, 0.3}, 0.2, kX, 0.5, kY);
  const Anchors anchors = AnchorsOf(s.tcp, s.objects);
  const PolicyAction grasp = TopDown(kX + Eigen::Vector3d(0.01, 0, -0.01), 0.5 + M_PI / 2, 0.0);
  float out[kAnchoredSize];
  EncodeAnchored(anchors, grasp, /*x_held=*/false, 0.04, out);
  EXPECT_EQ(out[0], kAnchorX);
  EXPECT_NEAR(out[1], kAnchorOffsetScale * 0.01, 1e-5);
  EXPECT_NEAR(out[3], -kAnchorOffsetScale * 0.01, 1e-5);
  EXPECT_NEAR(out[4], -1.0, 1e-5);  // a quarter turn from x's sides: cos 2d = -1
  const PolicyAction back = DecodeAnchored(anchors, out);
  EXPECT_LT((back.base_T_tcp_target.translation() - grasp.base_T_tcp_target.translation()).norm(), 1e-5);
  EXPECT_LT(HalfTurnError(TcpYaw(back.base_T_tcp_target.rotation()), 0.5 + M_PI / 2), 1e-5);
  EXPECT_NEAR(back.gripper_width_m, 0.0, 1e-6);
  // Where x is perceived elsewhere the same numbers decode to a grasp of it there.
  const Scene moved({0.4, 0, 0.3}, 0.2, kX + Eigen::Vector3d(0.05, 0, 0), 0.9, kY);
  const PolicyAction there = DecodeAnchored(AnchorsOf(moved.tcp, moved.objects), out);
  EXPECT_LT((there.base_T_tcp_target.translation() - grasp.base_T_tcp_target.translation() -
             Eigen::Vector3d(0.05, 0, 0)).norm(), 1e-5);
  EXPECT_LT(HalfTurnError(TcpYaw(there.base_T_tcp_target.rotation()), 0.9 + M_PI / 2), 1e-5);
}

TEST(AnchoredWaypoint, TheHandsHalfTurnIsTheSameLabel) {
  const Scene s({0.4, 0, 0.3}, 0.2, kX, 0.5, kY);
  const Anchors anchors = AnchorsOf(s.tcp, s.objects);
  float a[kAnchoredSize], b[kAnchoredSize];
  EncodeAnchored(anchors, TopDown(kX, 0.7, 0.08), false, 0.04, a);
  EncodeAnchored(anchors, TopDown(kX, 0.7 + M_PI, 0.08), false, 0.04, b);
  for (int i = 0; i < kAnchoredSize; ++i) EXPECT_NEAR(a[i], b[i], 1e-5) << i;
}

TEST(AnchoredWaypoint, XIsNoAnchorWhileHeldNorYFarAway) {
  const Scene s({0.5, 0.1, 0.06}, 0.2, kX, 0.5, kY);
  const Anchors anchors = AnchorsOf(s.tcp, s.objects);
  const PolicyAction lift = TopDown(kX + Eigen::Vector3d(0, 0, 0.1), 0.2, 0.0);
  float out[kAnchoredSize];
  EncodeAnchored(anchors, lift, /*x_held=*/true, 0.04, out);
  EXPECT_EQ(out[0], kAnchorTcp);
  EXPECT_NEAR(out[4], 1.0, 1e-5);  // the TCP's yaw kept
  const PolicyAction back = DecodeAnchored(anchors, out);
  EXPECT_LT((back.base_T_tcp_target.translation() - lift.base_T_tcp_target.translation()).norm(), 1e-5);
  // Over y (within the radius): against y, held or not.
  EncodeAnchored(anchors, TopDown(kY + Eigen::Vector3d(0.02, 0, 0.1), 0.2, 0.0), true, 0.04, out);
  EXPECT_EQ(out[0], kAnchorY);
  EncodeAnchored(anchors, TopDown(kY + Eigen::Vector3d(0.05, 0, 0.1), 0.2, 0.0), true, 0.04, out);
  EXPECT_EQ(out[0], kAnchorTcp);
}

TEST(AnchoredWaypoint, AnUnseenTopIsNoAnchor) {
  Scene s({0.4, 0, 0.3}, 0.2, kX, 0.5, kY);
  s.objects[0] = 0;  // x not perceived
  float out[kAnchoredSize];
  EncodeAnchored(AnchorsOf(s.tcp, s.objects), TopDown(kX, 0.5, 0.08), false, 0.04, out);
  EXPECT_EQ(out[0], kAnchorTcp);
}

TEST(AnchoredWaypoint, BadInputIsRefused) {
  const Scene s({0.4, 0, 0.3}, 0.2, kX, 0.5, kY);
  EXPECT_THROW(AnchorsOf(s.tcp, std::vector<float>(3, 0.0f)), std::invalid_argument);
  float out[kAnchoredSize] = {5, 0, 0, 0, 1, 0, 0};  // classes 0-4
  EXPECT_THROW(DecodeAnchored(AnchorsOf(s.tcp, s.objects), out), std::invalid_argument);
  out[0] = -1;
  EXPECT_THROW(DecodeAnchored(AnchorsOf(s.tcp, s.objects), out), std::invalid_argument);
}

TEST(AnchoredWaypoint, WithGripClassesWhereTheGripperActsIsAClassOfItsOwn) {
  const Scene s({0.4, 0, 0.3}, 0.2, kX, 0.5, kY);
  const Anchors anchors = AnchorsOf(s.tcp, s.objects);
  const PolicyAction over = TopDown(kX + Eigen::Vector3d(0, 0, 0.08), 0.5, 0.08);
  const PolicyAction at = TopDown(kX + Eigen::Vector3d(0, 0, -0.02), 0.5, 0.08);
  float a[kAnchoredSize], b[kAnchoredSize], c[kAnchoredSize];
  EncodeAnchored(anchors, over, false, 0.04, a, /*grip_classes=*/true, /*grip=*/false);
  EncodeAnchored(anchors, at, false, 0.04, b, true, true);
  EncodeAnchored(anchors, at, false, 0.04, c, /*grip_classes=*/false, /*grip=*/true);
  EXPECT_EQ(a[0], kAnchorX);
  EXPECT_EQ(b[0], 3);  // x where the gripper acts
  EXPECT_EQ(c[0], kAnchorX);  // no grip classes: the anchor alone
  EXPECT_EQ(AnchorOfClass(static_cast<int>(b[0])), kAnchorX);
  // Both decode against x.
  EXPECT_LT((DecodeAnchored(anchors, b).base_T_tcp_target.translation() - at.base_T_tcp_target.translation()).norm(), 1e-5);
  EXPECT_LT((DecodeAnchored(anchors, a).base_T_tcp_target.translation() - over.base_T_tcp_target.translation()).norm(),
            1e-5);
  EXPECT_EQ(NumAnchorClasses(false), 3);
  EXPECT_EQ(NumAnchorClasses(true), 5);
  EXPECT_EQ(AnchorOfClass(4), kAnchorY);
  // The TCP keeps one class.
  float d[kAnchoredSize];
  EncodeAnchored(anchors, TopDown(Eigen::Vector3d(0.2, 0.3, 0.2), 0.5, 0.08), false, 0.04, d, true, true);
  EXPECT_EQ(d[0], kAnchorTcp);
}

TEST(AcrossLongSide, ThePadsCloseAcrossTheLongSideWithTheLeastTurn) {
  for (double long_yaw : {-1.4, -0.3, 0.0, 0.8, 1.5}) {
    const Eigen::Vector2d along(std::cos(long_yaw), std::sin(long_yaw));
    for (double yaw : {-3.0, -1.0, 0.0, 0.5, 2.0, 3.1}) {
      const double turned = AcrossLongSide(yaw, long_yaw);
      // The pads close along the TCP's y axis (the Panda's fingers).
      const Eigen::Vector3d close = TopDownRotation(turned).col(1);
      EXPECT_NEAR(close.head<2>().dot(along), 0.0, 1e-9) << long_yaw << " " << yaw;
      EXPECT_LE(std::abs(turned - yaw), M_PI / 2 + 1e-9) << long_yaw << " " << yaw;
    }
  }
}

TEST(AcrossLongSide, AnchorsCarryXsLongSide) {
  Scene s({0.4, 0, 0.3}, 0.2, kX, 0.5, kY);
  s.objects[8] = 0.6f;  // relative to the TCP's yaw
  s.objects[9] = 0.7f;
  const Anchors anchors = AnchorsOf(s.tcp, s.objects);
  EXPECT_NEAR(anchors.long_yaw_x, 0.8, 1e-6);
  EXPECT_NEAR(anchors.long_strength_x, 0.7, 1e-6);
}

}  // namespace
}  // namespace tts::policy
