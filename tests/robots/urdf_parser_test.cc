#include "robots/urdf_parser.h"

#include <cstdlib>
#include <string>

#include <gtest/gtest.h>

namespace tts::robots {
namespace {

std::string DataPath(const std::string& relative) {
  const char* dir = std::getenv("TTS_DATA_DIR");
  return std::string(dir ? dir : TTS_SOURCE_DATA_DIR) + "/" + relative;
}

std::string Robot(const std::string& body) {
  return "<?xml version=\"1.0\"?><robot name=\"r\">" + body + "</robot>";
}

TEST(UrdfParser, CheckUrdfAcceptsThePanda) {
  const std::string cmd = "check_urdf " + DataPath("robots/franka_panda/panda.urdf") + " > /dev/null";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
}

TEST(UrdfParser, LoadsThePandaWithLimitsAndMassesFromFacts) {
  const RobotDescription panda = LoadUrdfFile(DataPath("robots/franka_panda/panda.urdf"));
  EXPECT_EQ(panda.links[0].name, "panda_link0");
  const Joint& j4 = panda.joints[panda.JointIndex("panda_joint4")];
  EXPECT_EQ(j4.type, JointType::kRevolute);
  EXPECT_DOUBLE_EQ(j4.lower, -3.0718);
  EXPECT_DOUBLE_EQ(j4.upper, -0.0698);
  EXPECT_DOUBLE_EQ(j4.max_velocity, 2.175);
  EXPECT_DOUBLE_EQ(j4.max_effort, 87);
  EXPECT_DOUBLE_EQ(panda.links[panda.LinkIndex("panda_link1")].inertial.mass_kg, 4.9707);
  const Joint& finger2 = panda.joints[panda.JointIndex("panda_finger_joint2")];
  ASSERT_TRUE(finger2.mimic.has_value());
  EXPECT_EQ(panda.joints[finger2.mimic->joint].name, "panda_finger_joint1");
  EXPECT_EQ(finger2.type, JointType::kPrismatic);
  EXPECT_DOUBLE_EQ(finger2.upper, 0.04);
  // Parents come before children.
  for (const Joint& j : panda.joints) EXPECT_LT(j.parent_link, j.child_link);
}

TEST(UrdfParser, ReadsCapsulesAndKeepsOtherShapes) {
  const RobotDescription r = ParseUrdf(Robot(R"(
    <link name="a">
      <collision><geometry><capsule radius="0.05" length="0.2"/></geometry></collision>
      <collision><geometry><cylinder radius="0.03" length="0.1"/></geometry></collision>
      <visual><geometry><sphere radius="0.02"/></geometry></visual>
    </link>)"), "<test>");
  ASSERT_EQ(r.links[0].collisions.size(), 2u);
  EXPECT_EQ(r.links[0].collisions[0].geometry.type, Geometry::Type::kCapsule);
  EXPECT_DOUBLE_EQ(r.links[0].collisions[0].geometry.radius_m, 0.05);
  EXPECT_DOUBLE_EQ(r.links[0].collisions[0].geometry.length_m, 0.2);
  EXPECT_EQ(r.links[0].collisions[1].geometry.type, Geometry::Type::kCylinder);
  EXPECT_EQ(r.links[0].visuals[0].geometry.type, Geometry::Type::kSphere);
}

// A bad URDF gives one UrdfError that names the source and the element.
void ExpectError(const std::string& xml, const std::string& must_mention) {
  try {
    ParseUrdf(xml, "bad.urdf");
    FAIL() << "no error for: " << xml;
  } catch (const UrdfError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("bad.urdf"), std::string::npos) << message;
    EXPECT_NE(message.find(must_mention), std::string::npos) << message;
  }
}

TEST(UrdfParser, BadFilesNameTheFileAndElement) {
  ExpectError("<robot name='r'><link name='a'>", "XML");
  ExpectError("<notrobot/>", "<robot>");
  ExpectError(Robot("<link name='a'/><link name='b'/>"
                    "<joint name='j' type='revolute'><parent link='a'/><child link='b'/></joint>"),
              "j");
  ExpectError(Robot("<link name='a'/><link name='b'/>"
                    "<joint name='j' type='fixed'><parent link='a'/><child link='zz'/></joint>"),
              "zz");
  ExpectError(Robot("<link name='a'><collision><geometry><box size='0 1 1'/></geometry></collision></link>"),
              "link 'a'");
  ExpectError(Robot("<link name='a'/><link name='b'/>"
                    "<joint name='j' type='revolute'><parent link='a'/><child link='b'/>"
                    "<limit lower='1' upper='-1' effort='1' velocity='1'/></joint>"),
              "joint 'j'");
}

TEST(UrdfParser, MissingFileIsAnError) {
  EXPECT_THROW(LoadUrdfFile("/nonexistent/robot.urdf"), UrdfError);
}

}  // namespace
}  // namespace tts::robots
