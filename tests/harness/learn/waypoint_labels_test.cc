#include "harness/learn/waypoint_labels.h"

#include <gtest/gtest.h>

namespace tts::learn {
namespace {

dataset::Action At(double x, double z, double width) {
  dataset::Action a;
  a.base_T_tcp_target.translation() = Eigen::Vector3d(x, 0, z);
  a.gripper_width_m = width;
  return a;
}

// A pick the way the expert streams it: a move down (frames 0-3), a hold (4-5), a grasp at the
// held pose (6), a hold while the gripper closes (7-8), a move up (9-11), a hold (12-13).
std::vector<dataset::Action> Pick() {
  std::vector<dataset::Action> a;
  for (double z : {0.20, 0.15, 0.10, 0.05}) a.push_back(At(0.5, z, 0.08));
  a.push_back(At(0.5, 0.02, 0.08));
  a.push_back(At(0.5, 0.02, 0.08));
  for (int i = 0; i < 3; ++i) a.push_back(At(0.5, 0.02, 0.0));
  for (double z : {0.06, 0.10, 0.14}) a.push_back(At(0.5, z, 0.0));
  a.push_back(At(0.5, 0.14, 0.0));
  a.push_back(At(0.5, 0.14, 0.0));
  return a;
}

TEST(WaypointLabels, HoldStartsAndOpeningChangesAreWaypoints) {
  // Frame 5: the hold at the bottom starts; 6: the grasp; 12: the hold at the top.
  EXPECT_EQ(WaypointFrames(Pick()), (std::vector<int>{5, 6, 12}));
}

TEST(WaypointLabels, EachFrameHeadsForTheNextWaypoint) {
  const auto next = NextWaypointPerFrame(WaypointFrames(Pick()), 14);
  // Moving down: the bottom; at the bottom: the grasp; grasping and lifting: the top; the
  // final hold: the last frame.
  EXPECT_EQ(next, (std::vector<int>{5, 5, 5, 5, 5, 6, 12, 12, 12, 12, 12, 12, 13, 13}));
}

TEST(WaypointLabels, TheGripperActsAtTheBottomAndAtTheGraspNotAtTheTop) {
  EXPECT_EQ(GripWaypoints(Pick(), WaypointFrames(Pick())), (std::vector<bool>{true, true, false}));
  // A pause over the object before the descent is a waypoint on the way.
  std::vector<dataset::Action> a = {At(0.5, 0.30, 0.08), At(0.5, 0.25, 0.08), At(0.5, 0.25, 0.08)};
  for (const auto& p : Pick()) a.push_back(p);
  const auto frames = WaypointFrames(a);
  ASSERT_EQ(frames, (std::vector<int>{2, 8, 9, 15}));
  EXPECT_EQ(GripWaypoints(a, frames), (std::vector<bool>{false, true, true, false}));
}

TEST(WaypointLabels, SlowMovesAndSmallRotationsStillMove) {
  auto a = Pick();
  // A rotation of 0.01 rad at frame 13 is a move (the hold at 12 ends; 13 is no hold start yet).
  a[13].base_T_tcp_target.linear() = Eigen::AngleAxisd(0.01, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  a.push_back(a[13]);
  EXPECT_EQ(WaypointFrames(a), (std::vector<int>{5, 6, 12, 14}));
}

TEST(WaypointLabels, NoWaypointsLabelEveryFrameWithTheLast) {
  EXPECT_EQ(NextWaypointPerFrame({}, 3), (std::vector<int>{2, 2, 2}));
  EXPECT_TRUE(WaypointFrames({}).empty());
}

}  // namespace
}  // namespace tts::learn
