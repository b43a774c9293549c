// Grasping by physics: friction between the pads and the object holds it; nothing attaches.
// The same for the Franka Hand and the human hand (its digits run the same gripper model).

#include <string>
#include <type_traits>

#include <gtest/gtest.h>

#include "harness/demo/pick_demo.h"
#include "harness/world/world.h"
#include "robots/bullet/bullet_robot.h"
#include "tests/support/servoed_world.h"

namespace tts {
namespace {

world::ObjectSpec Object(robots::Geometry::Type type, double size, double mass) {
  world::ObjectSpec o;
  o.name = "object";
  o.geometry.type = type;
  o.mass_kg = mass;
  o.geometry.box_size_m.setConstant(size);
  o.geometry.radius_m = size / 2;
  o.geometry.length_m = 0.08;
  o.pose.translation() << 0.5, 0.0, size / 2;
  return o;
}

void ExpectHeld(const demo::PickReport& r) {
  for (const auto& p : r.phases) std::cout << "  " << p.name << " @" << p.end_time_s << " s: " << p.detail << "\n";
  EXPECT_TRUE(r.grasp_detected);
  EXPECT_TRUE(r.lifted) << "object rose " << r.object_lift_m << " m";
  EXPECT_LT(r.slip_m, 0.005) << "slip relative to the hand";
}

// Every test runs with the Panda (ServoedWorld) and with the human hand (ServoedHandWorld).
template <typename Rig>
class Grasp : public ::testing::Test {};
class RigNames {
 public:
  template <typename Rig>
  static std::string GetName(int) {
    return std::is_same_v<Rig, testing::ServoedWorld> ? "FrankaHand" : "HumanHand";
  }
};
using Rigs = ::testing::Types<testing::ServoedWorld, testing::ServoedHandWorld>;
TYPED_TEST_SUITE(Grasp, Rigs, RigNames);

TYPED_TEST(Grasp, CubeOf4cmAnd100gIsLiftedAndHeld5s) {
  TypeParam rig;
  const int cube = rig.world.AddObject(Object(robots::Geometry::Type::kBox, 0.04, 0.1));
  ExpectHeld(demo::RunPick(&rig.world, &rig.backend, cube));
  EXPECT_EQ(rig.world.HealthProblem(), "");
}

TYPED_TEST(Grasp, CylinderLyingOnItsSideIsLiftedAndHeld) {
  TypeParam rig;
  world::ObjectSpec cyl = Object(robots::Geometry::Type::kCylinder, 0.04, 0.2);
  cyl.pose.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();  // axis along x
  const int id = rig.world.AddObject(cyl);
  ExpectHeld(demo::RunPick(&rig.world, &rig.backend, id));
}

TYPED_TEST(Grasp, SphereOf5cmIsLiftedAndHeld) {
  TypeParam rig;
  const int id = rig.world.AddObject(Object(robots::Geometry::Type::kSphere, 0.05, 0.1));
  ExpectHeld(demo::RunPick(&rig.world, &rig.backend, id));
}

TYPED_TEST(Grasp, ClosingOnAirReportsNothingGrasped) {
  TypeParam rig;
  rig.backend.GripperGrasp(0.04, 0.05, 40, 0.01, 0.01);
  for (int i = 0; i < 960 && (i < 10 || rig.backend.ReadState().gripper_busy); ++i) rig.world.Step();
  const robots::RobotState s = rig.backend.ReadState();
  EXPECT_FALSE(s.gripper_busy);
  EXPECT_FALSE(s.grasp_detected);
  EXPECT_LT(s.gripper_width_m, 0.002);
}

}  // namespace
}  // namespace tts
