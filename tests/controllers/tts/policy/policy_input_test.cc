// The Action Policy's featurizer: rotations and actions round-trip, track points sit in their
// slots inside their masks, and the input carries the subgoal's masks and where x and y are
// relative to the TCP (from depth and the camera pose).

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "common/relations/vocabulary.h"
#include "controllers/tts/policy/policy_input.h"
#include "tests/controllers/tts/relation/two_block_views.h"

namespace tts::policy {
namespace {

using relation::testing::PerceiveTwoBlocks;
using relation::testing::TwoBlockViews;

TEST(PolicyInput, RotationsRoundTripThroughSixNumbers) {
  const Eigen::Matrix3d R =
      (Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(2.9, Eigen::Vector3d(1, 1, 0).normalized()))
          .toRotationMatrix();
  const auto r6 = RotationTo6d(R);
  EXPECT_LT((RotationFrom6d(r6.data()) - R).norm(), 1e-6);
  const float zeros[6] = {0, 0, 0, 0, 0, 0};
  EXPECT_LT((RotationFrom6d(zeros) - Eigen::Matrix3d::Identity()).norm(), 1e-12);
}

TEST(PolicyInput, ActionsAreRelativeToTheTcpAndRoundTrip) {
  Eigen::Isometry3d now = Eigen::Isometry3d::Identity();
  now.translation() = Eigen::Vector3d(0.4, -0.1, 0.3);
  PolicyAction target;
  target.base_T_tcp_target.linear() = Eigen::AngleAxisd(3.0, Eigen::Vector3d::UnitX()).toRotationMatrix();
  target.base_T_tcp_target.translation() = Eigen::Vector3d(0.45, -0.1, 0.2);
  target.gripper_width_m = 0.03;
  float enc[kActionSize];
  EncodeAction(now, target, enc);
  EXPECT_NEAR(enc[0], 0.5, 1e-5);  // 5 cm in units of 10 cm
  EXPECT_NEAR(enc[2], -1.0, 1e-5);
  EXPECT_NEAR(enc[9], 0.3, 1e-5);
  const PolicyAction back = DecodeAction(now, enc);
  EXPECT_LT((back.base_T_tcp_target.matrix() - target.base_T_tcp_target.matrix()).norm(), 1e-5);
  EXPECT_NEAR(back.gripper_width_m, 0.03, 1e-7);
  enc[9] = -0.2;  // a negative opening is no opening
  EXPECT_EQ(DecodeAction(now, enc).gripper_width_m, 0.0);
}

TEST(PolicyInput, RelativeRotationsAreInTheTcpFrameAndRoundTrip) {
  Eigen::Isometry3d now = Eigen::Isometry3d::Identity();
  now.linear() = (Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()))
                     .toRotationMatrix();
  PolicyAction target;
  target.base_T_tcp_target.linear() = now.linear() * Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  float enc[kActionSize];
  EncodeAction(now, target, enc, /*relative_rotation=*/true);
  // A turn of 0.3 rad about the TCP's z: the first column (cos, sin, 0).
  EXPECT_NEAR(enc[3], std::cos(0.3), 1e-5);
  EXPECT_NEAR(enc[4], std::sin(0.3), 1e-5);
  const PolicyAction back = DecodeAction(now, enc, true);
  EXPECT_LT((back.base_T_tcp_target.linear() - target.base_T_tcp_target.linear()).norm(), 1e-5);
  EXPECT_NEAR(TcpYaw(now.linear()), 0.4, 1e-9);
  // A turn of 2.8 rad is the same grasp as one of 2.8 - pi: that is the label.
  target.base_T_tcp_target.linear() = now.linear() * Eigen::AngleAxisd(2.8, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EncodeAction(now, target, enc, true);
  EXPECT_NEAR(std::atan2(enc[4], enc[3]), 2.8 - M_PI, 1e-5);
}

TEST(PolicyInput, TrackPointsSitInTheirSlotsInsideTheirMasks) {
  const auto views = TwoBlockViews();
  const auto instances = PerceiveTwoBlocks(views);
  perception::Mask mx, my;
  SubgoalMasks(views[0], instances[0], {"red_block", "blue_block", 0, 0}, &mx, &my);
  const track::TrackViewInput in = SeedTrackView(views[0], mx, my, 8);
  ASSERT_EQ(in.points(), 8);
  for (int q = 0; q < 8; ++q) {
    EXPECT_EQ(in.role[q], q < 4 ? 0 : 1);
    ASSERT_TRUE(in.present[q]);
    const int u = static_cast<int>(in.uv[2 * q]), v = static_cast<int>(in.uv[2 * q + 1]);
    EXPECT_EQ(views[0].segmentation.at(u, v), q < 4 ? 1 : 2) << q;
  }
  // An instance that is not perceived leaves its slots absent.
  SubgoalMasks(views[0], instances[0], {"red_block", "green_block", 0, 0}, &mx, &my);
  const track::TrackViewInput half = SeedTrackView(views[0], mx, my, 8);
  for (int q = 4; q < 8; ++q) EXPECT_FALSE(half.present[q]);
}

TEST(PolicyInput, CarriesTheMasksAndWhereXAndYAreFromTheTcp) {
  const auto views = TwoBlockViews();
  const auto instances = PerceiveTwoBlocks(views);
  robots::RobotState robot;
  robot.base_T_tcp.translation() = Eigen::Vector3d(0.1, 0.0, 0.0);
  robot.gripper_width_m = 0.08;
  const SubgoalSpec sg{"red_block", "blue_block", relations::Code(relations::kApart), relations::Code(relations::kOn)};
  const PolicyInput in = BuildPolicyInput(views, instances, robot, sg, 16, nullptr, nullptr, /*object_estimates=*/true);
  ASSERT_EQ(in.images.size(), 2u * 16 * 16 * kImageChannels);
  EXPECT_EQ(in.images[(3 * 16 + 3) * kImageChannels + 3], 255);   // x's mask at (3, 3)
  EXPECT_EQ(in.images[(3 * 16 + 3) * kImageChannels + 4], 0);
  EXPECT_EQ(in.images[(11 * 16 + 11) * kImageChannels + 4], 255);  // y's mask at (11, 11)
  EXPECT_EQ(in.images[(3 * 16 + 3) * kImageChannels + 0], 200);   // red
  ASSERT_EQ(static_cast<int>(in.subgoal.size()), SubgoalSize());
  ASSERT_EQ(static_cast<int>(in.proprio.size()), kProprioSize);
  EXPECT_NEAR(in.proprio[0], 1.0, 1e-6);  // TCP x, 10 cm units
  // Red's pixels (u, v in [2, 6), 2 m deep, f = 10, c = 8) are centred at (-0.8, -0.8, 2) in the
  // camera, 5 m above the origin: (-0.8, -0.8, 7) in the base frame, minus the TCP's (0.1, 0, 0).
  const int rel = 2 * kNumViews * kGeometrySize;
  EXPECT_NEAR(in.subgoal[rel + 0], -9.0, 1e-4);
  EXPECT_NEAR(in.subgoal[rel + 1], -8.0, 1e-4);
  EXPECT_NEAR(in.subgoal[rel + 2], 70.0, 1e-4);
  EXPECT_EQ(in.subgoal[rel + 6], 1.0f);  // x seen
  EXPECT_EQ(in.subgoal[rel + 7], 1.0f);  // y seen
  const int R = static_cast<int>(relations::Vocabulary().size());
  EXPECT_EQ(in.subgoal[rel + 8 + relations::Code(relations::kApart)], 1.0f);
  EXPECT_EQ(in.subgoal[rel + 8 + R + relations::Code(relations::kOn)], 1.0f);
  EXPECT_TRUE(in.track.empty());
  // The object estimates: red's top (a flat square, all 2 m deep) has the same centre.
  ASSERT_EQ(in.objects.size(), 2u * kObjectFeatures);
  EXPECT_EQ(in.objects[0], 1.0f);
  EXPECT_NEAR(in.objects[1], -9.0, 0.5);
  EXPECT_NEAR(in.objects[2], -8.0, 0.5);
  EXPECT_NEAR(in.objects[3], 70.0, 1e-3);
  EXPECT_EQ(in.objects[kObjectFeatures], 1.0f);  // blue seen
  EXPECT_TRUE(BuildPolicyInput(views, instances, robot, sg, 16).objects.empty());  // not asked for
  // Views of another size than the policy takes are refused.
  EXPECT_THROW(BuildPolicyInput(views, instances, robot, sg, 32), std::invalid_argument);
}

TEST(PolicyInput, YFromTheThirdPersonViewWhenItSeesY) {
  // The eye-in-hand view (views[1]) sits 1 m further along x and sees blue 10 cm deeper (the
  // cameras look up +z): the union's top is its part alone, 1 m off the third-person view's.
  auto views = TwoBlockViews();
  views[1].world_T_cam.translation().x() = 1.0;
  for (int v = 10; v < 14; ++v)
    for (int u = 10; u < 14; ++u) views[1].depth_m.at(u, v) = 2.2f;
  auto instances = PerceiveTwoBlocks(views);
  robots::RobotState robot;
  const SubgoalSpec sg{"red_block", "blue_block", relations::Code(relations::kApart), relations::Code(relations::kOn)};
  const PolicyInput both = BuildPolicyInput(views, instances, robot, sg, 16, nullptr, nullptr, true);
  const PolicyInput third = BuildPolicyInput(views, instances, robot, sg, 16, nullptr, nullptr, true, true);
  // Blue's pixels (u, v in [10, 14), f = 10, c = 8) are centred 0.4 m per metre of depth off
  // the axis: x = 0.84 m from the third-person camera (2.1 m deep), 1 + 0.88 m from the other.
  EXPECT_NEAR(both.objects[kObjectFeatures + 1], 18.8, 0.5);  // 10 cm units
  EXPECT_NEAR(third.objects[kObjectFeatures + 1], 8.4, 0.5);
  EXPECT_NEAR(third.objects[kObjectFeatures + 3], 71.0, 1e-3);  // 5 m + 2.1 m
  // x's estimate is the union's either way.
  for (int k = 0; k < kObjectFeatures; ++k) EXPECT_EQ(both.objects[k], third.objects[k]) << k;
  // Not seen from the third-person view: from both views (here the other alone).
  instances[0].erase(std::remove_if(instances[0].begin(), instances[0].end(),
                                    [](const perception::InstanceView& i) { return i.label == "blue_block"; }),
                     instances[0].end());
  const PolicyInput hidden = BuildPolicyInput(views, instances, robot, sg, 16, nullptr, nullptr, true, true);
  EXPECT_EQ(hidden.objects[kObjectFeatures], 1.0f);
  EXPECT_NEAR(hidden.objects[kObjectFeatures + 1], 18.8, 0.5);
}

}  // namespace
}  // namespace tts::policy
