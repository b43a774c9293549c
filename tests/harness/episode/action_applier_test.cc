#include "harness/episode/action_applier.h"

#include <gtest/gtest.h>

namespace tts::episode {
namespace {

// Records what the applier asks of the robot.
class FakeBackend final : public robots::RobotBackend {
 public:
  robots::RobotState state;
  int tcp_commands = 0, moves = 0, grasps = 0, joint_commands = 0;
  double last_width = -1;
  bool reachable = true;

  robots::RobotState ReadState() const override { return state; }
  void CommandJoints(const robots::Vector7d&) override { ++joint_commands; }
  bool CommandTcp(const Eigen::Isometry3d&) override {
    ++tcp_commands;
    return reachable;
  }
  void GripperMove(double width, double) override {
    ++moves;
    last_width = width;
  }
  void GripperGrasp(double width, double, double, double, double) override {
    ++grasps;
    last_width = width;
  }
  void GripperStop() override {}
};

controllers::Action Width(double w) {
  controllers::Action a;
  a.gripper_width_m = w;
  return a;
}

TEST(ActionApplier, StreamsTheArmTargetEveryStepAndTheGripperOnlyOnChange) {
  FakeBackend robot;
  robot.state.gripper_width_m = 0.08;
  ActionApplier applier(&robot);
  for (int i = 0; i < 5; ++i) applier.Apply(Width(0.08));  // open and asked open: nothing to do
  EXPECT_EQ(robot.tcp_commands, 5);
  EXPECT_EQ(robot.moves + robot.grasps, 0);

  for (int i = 0; i < 5; ++i) applier.Apply(Width(0.0));  // close: one grasp, not five
  EXPECT_EQ(robot.grasps, 1);
  robot.state.gripper_width_m = 0.04;  // closed on an object
  for (int i = 0; i < 5; ++i) applier.Apply(Width(0.0));
  EXPECT_EQ(robot.grasps, 1);

  for (int i = 0; i < 5; ++i) applier.Apply(Width(0.08));  // open again: one move
  EXPECT_EQ(robot.moves, 1);
  EXPECT_DOUBLE_EQ(robot.last_width, 0.08);
}

TEST(ActionApplier, SmallWidthChangesDoNotRestartTheGripper) {
  FakeBackend robot;
  robot.state.gripper_width_m = 0.05;
  ActionApplier applier(&robot);
  applier.Apply(Width(0.055));
  applier.Apply(Width(0.045));
  EXPECT_EQ(robot.moves + robot.grasps, 0);
}

TEST(ActionApplier, ReportsAnUnreachableTarget) {
  FakeBackend robot;
  robot.reachable = false;
  ActionApplier applier(&robot);
  EXPECT_FALSE(applier.Apply(Width(0.08)).ik_ok);
  applier.Hold();
  EXPECT_EQ(robot.joint_commands, 1);
}

}  // namespace
}  // namespace tts::episode
