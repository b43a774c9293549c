// The wall-clock runner (tts run --backend franka) without a robot: a kinematic fake arm behind
// the real safety layer. A controller is stepped until the duration, its actions reach the arm
// through the ActionApplier, the trace has a line per step; a controller's failure, a backend
// error and an interrupt each end the run and say so; views come from the camera source.

#include "harness/episode/wall_clock_runner.h"

#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "common/config/data_path.h"
#include "controllers/scripted/tcp_square_controller.h"
#include "robots/urdf_parser.h"

namespace tts::episode {
namespace {

robots::InverseKinematics PandaIk() {
  return robots::InverseKinematics(robots::KinematicChain(
      robots::LoadUrdfFile(config::ResolveDataPath("robots/franka_panda/panda.urdf")), "panda_link0", "panda_tcp"));
}

// An arm that is wherever it was last told to be.
class KinematicArm final : public robots::RobotBackend {
 public:
  KinematicArm() : ik_(PandaIk()) {
    state_.q << 0, -M_PI / 4, 0, -3 * M_PI / 4, 0, M_PI / 2, M_PI / 4;
    state_.base_T_tcp = ik_.chain().FK(state_.q);
    state_.gripper_width_m = 0.08;
  }
  robots::RobotState ReadState() const override { return state_; }
  void CommandJoints(const robots::Vector7d& q) override {
    state_.q = q;
    state_.base_T_tcp = ik_.chain().FK(q);
  }
  bool CommandTcp(const Eigen::Isometry3d&) override { return false; }  // the safety layer solves IK
  void GripperMove(double width, double) override { state_.gripper_width_m = width; }
  void GripperGrasp(double width, double, double, double, double) override {
    state_.gripper_width_m = width;
    ++grasps;
  }
  void GripperStop() override {}
  int grasps = 0;

 private:
  robots::InverseKinematics ik_;
  robots::RobotState state_;
};

// Declares failure on its third step.
class Quitter final : public controllers::Controller {
 public:
  controllers::ControllerSpecs specs() const override { return {}; }
  void Reset(const controllers::EpisodeInfo&, const controllers::GroundTruth*) override {}
  controllers::Action Step(const controllers::Observation& obs, controllers::StepReport* r) override {
    views_seen = obs.views.size();
    if (++steps == 3) {
      r->declare_failure = true;
      r->failure_reason = "gave up";
    }
    controllers::Action a;
    a.base_T_tcp_target = obs.robot.base_T_tcp;
    return a;
  }
  int steps = 0;
  size_t views_seen = 0;
};

class OneView final : public robots::CameraSource {
 public:
  const std::vector<robots::CameraFrame>& Capture() override { return frames_; }

 private:
  std::vector<robots::CameraFrame> frames_{robots::CameraFrame{}};
};

TEST(WallClockRunner, StepsTheControllerOnTheArmThroughTheSafetyLayerUntilTheDuration) {
  KinematicArm arm;
  robots::SafeBackend safe(&arm, PandaIk(), robots::PandaSafetyLimits(), 1.0 / 15);
  controllers::TcpSquareOptions o;
  o.speed_mps = 0.2;
  o.dwell_s = 0.0;
  o.side_m = 0.05;  // a corner every 0.25 s
  controllers::TcpSquareController square(o);
  WallClockRunOptions options;
  options.duration_s = 1.0;
  options.trace_path = ::testing::TempDir() + "wall_clock_runner_test.jsonl";
  const Eigen::Vector3d start = arm.ReadState().base_T_tcp.translation();
  const WallClockRunResult r = RunOnWallClock(&square, &safe, options);
  EXPECT_EQ(r.ended_by, "duration");
  EXPECT_GT(r.steps, 0);
  EXPECT_EQ(r.ik_failures, 0);
  EXPECT_GT(arm.grasps, 0);  // the square closed the gripper at a corner
  EXPECT_GT((arm.ReadState().base_T_tcp.translation() - start).norm(), 1e-3);  // it moved
  std::ifstream trace(options.trace_path);
  int lines = 0;
  for (std::string line; std::getline(trace, line);) lines += line.find("\"type\":\"step\"") != std::string::npos;
  EXPECT_EQ(lines, r.steps);
}

TEST(WallClockRunner, AControllersFailureABackendErrorOrAnInterruptEndsTheRun) {
  KinematicArm arm;
  robots::SafeBackend safe(&arm, PandaIk(), robots::PandaSafetyLimits(), 1.0 / 15);
  OneView camera;
  Quitter quitter;
  WallClockRunOptions options;
  options.duration_s = 30.0;
  options.cameras = &camera;
  WallClockRunResult r = RunOnWallClock(&quitter, &safe, options);
  EXPECT_EQ(r.ended_by, "controller: gave up");
  EXPECT_EQ(quitter.views_seen, 1u);

  Quitter other;
  int calls = 0;
  options.backend_error = [&calls] { return ++calls > 2 ? std::string("reflex") : std::string(); };
  EXPECT_EQ(RunOnWallClock(&other, &safe, options).ended_by, "backend: reflex");

  Quitter third;
  options.backend_error = nullptr;
  options.interrupted = [] { return true; };
  r = RunOnWallClock(&third, &safe, options);
  EXPECT_EQ(r.ended_by, "interrupted");
  EXPECT_EQ(r.steps, 0);
}

}  // namespace
}  // namespace tts::episode
