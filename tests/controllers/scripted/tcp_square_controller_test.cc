// tcp_square: the square's corners relative to where the TCP started, the dwell, the gripper
// closing and opening at alternate corners, no camera or ground truth needed; its settings
// strict (unknown keys and out-of-range values refused with the key named).

#include "controllers/scripted/tcp_square_controller.h"

#include <gtest/gtest.h>

#include "common/config/data_path.h"
#include "controllers/registry.h"

namespace tts::controllers {
namespace {

TEST(TcpSquareController, TracesTheSquareFromItsStartAndCyclesTheGripper) {
  TcpSquareOptions o;
  o.side_m = 0.1;
  o.speed_mps = 0.1;  // 1 s an edge
  o.dwell_s = 0.5;
  TcpSquareController c(o);
  EXPECT_FALSE(c.specs().privileged);
  EXPECT_FALSE(c.specs().needs_cameras);
  EXPECT_FALSE(c.specs().needs_segmentation);
  c.Reset({}, nullptr);
  Observation obs;
  obs.robot.base_T_tcp.translation() << 0.3, 0.0, 0.5;
  obs.t_s = 10.0;  // the clock need not start at 0
  auto at = [&](double t, StepReport* r = nullptr) {
    obs.t_s = 10.0 + t;
    return c.Step(obs, r);
  };
  EXPECT_TRUE(at(0).base_T_tcp_target.translation().isApprox(Eigen::Vector3d(0.3, 0, 0.5)));
  EXPECT_TRUE(at(0.5).base_T_tcp_target.translation().isApprox(Eigen::Vector3d(0.35, 0, 0.5)));
  StepReport r;
  const Action corner1 = at(1.2, &r);
  EXPECT_TRUE(corner1.base_T_tcp_target.translation().isApprox(Eigen::Vector3d(0.4, 0, 0.5)));
  EXPECT_EQ(r.events, std::vector<std::string>{"corner 1"});
  EXPECT_DOUBLE_EQ(corner1.gripper_width_m, 0.08);
  const Action corner2 = at(2.6);  // second edge ends at 2.5 s
  EXPECT_TRUE(corner2.base_T_tcp_target.translation().isApprox(Eigen::Vector3d(0.4, 0.1, 0.5)));
  EXPECT_DOUBLE_EQ(corner2.gripper_width_m, 0.0);   // closes at corner 2
  EXPECT_DOUBLE_EQ(at(3.5).gripper_width_m, 0.0);   // and stays closed along the next edge
  EXPECT_DOUBLE_EQ(at(4.1).gripper_width_m, 0.08);  // opens at corner 3
  EXPECT_TRUE(at(6.0).base_T_tcp_target.translation().isApprox(Eigen::Vector3d(0.3, 0, 0.5)));   // back
  EXPECT_TRUE(at(6.5).base_T_tcp_target.translation().isApprox(Eigen::Vector3d(0.35, 0, 0.5)));  // lap 2
}

TEST(TcpSquareController, ItsSettingsAreStrictAndItsYamlIsTheDefaults) {
  const auto from_file =
      MakeConfiguredController("tcp_square", {config::ResolveDataPath("controllers/configs/tcp_square.yaml"), {}});
  EXPECT_EQ(from_file.settings, MakeConfiguredController("tcp_square", {"", {}}).settings);
  EXPECT_NO_THROW(MakeConfiguredController("tcp_square", {"", {"side_m=0.05", "gripper=false"}}));
  EXPECT_THROW(MakeConfiguredController("tcp_square", {"", {"sides=0.05"}}), config::ConfigError);
  try {
    MakeConfiguredController("tcp_square", {"", {"speed_mps=5"}});
    FAIL();
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("speed_mps"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tts::controllers
