#include "robots/urdf_parser.h"

#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "common/config/data_path.h"

namespace tts::robots {
namespace {

std::string DataPath(const std::string& relative) { return config::ResolveDataPath(relative); }

std::string Robot(const std::string& body) { return "<?xml version=\"1.0\"?><robot name=\"r\">" + body + "</robot>"; }

TEST(UrdfParser, CheckUrdfAcceptsThePanda) {
  const std::string cmd = "check_urdf " + DataPath("robots/franka_panda/panda.urdf") + " > /dev/null";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
}

TEST(UrdfParser, CheckUrdfAcceptsTheHumanHand) {
  const std::string cmd = "check_urdf " + DataPath("robots/human_hand/hand.urdf") + " 2>&1 | grep -qi error";
  EXPECT_NE(std::system(cmd.c_str()), 0) << "check_urdf reports an error: " << cmd;
  const std::string ok = "check_urdf " + DataPath("robots/human_hand/hand.urdf") + " > /dev/null 2>&1";
  EXPECT_EQ(std::system(ok.c_str()), 0) << ok;
}

// The hand keeps the Franka Hand's conventions (hand.urdf's header), which the relations, the
// gripper and the expert rely on.
TEST(UrdfParser, LoadsTheHumanHandWithThePandasGripperConventions) {
  const RobotDescription hand = LoadUrdfFile(DataPath("robots/human_hand/hand.urdf"));
  const RobotDescription panda = LoadUrdfFile(DataPath("robots/franka_panda/panda.urdf"));
  EXPECT_EQ(hand.links[0].name, "hand_base");
  for (const auto& [h, p] : std::vector<std::pair<std::string, std::string>>{
           {"hand_finger_joint", "panda_finger_joint1"}, {"hand_thumb_joint", "panda_finger_joint2"}}) {
    const Joint& a = hand.joints[hand.JointIndex(h)];
    const Joint& b = panda.joints[panda.JointIndex(p)];
    EXPECT_EQ(a.type, JointType::kPrismatic) << h;
    EXPECT_DOUBLE_EQ(a.lower, b.lower) << h;
    EXPECT_DOUBLE_EQ(a.upper, b.upper) << h;
    EXPECT_TRUE(a.axis.isApprox(b.axis)) << h;
    EXPECT_TRUE(a.parent_T_joint.isApprox(b.parent_T_joint)) << h;
    EXPECT_EQ(a.mimic.has_value(), b.mimic.has_value()) << h;
  }
  EXPECT_EQ(hand.joints[hand.joints[hand.JointIndex("hand_thumb_joint")].mimic->joint].name, "hand_finger_joint");
  // The pads: the same boxes at the same place in the digit frames.
  for (const auto& [h, p] : std::vector<std::pair<std::string, std::string>>{{"hand_finger", "panda_leftfinger"},
                                                                             {"hand_thumb", "panda_rightfinger"}}) {
    const Shape& pad_h = hand.links[hand.LinkIndex(h)].collisions.back();
    const Shape& pad_p = panda.links[panda.LinkIndex(p)].collisions.back();
    EXPECT_TRUE(pad_h.geometry.box_size_m.isApprox(pad_p.geometry.box_size_m)) << h;
    EXPECT_TRUE(pad_h.link_T_shape.isApprox(pad_p.link_T_shape)) << h;
  }
  // The TCP is 0.1034 m down the palm's z, as panda_tcp is from panda_hand.
  const Joint& tcp = hand.joints[hand.links[hand.LinkIndex("hand_tcp")].parent_joint];
  EXPECT_EQ(hand.links[tcp.parent_link].name, "hand_palm");
  EXPECT_TRUE(tcp.parent_T_joint.translation().isApprox(Eigen::Vector3d(0, 0, 0.1034)));
  // Skin-coloured, not the Franka's white and grey: every shape of the palm and the digits is
  // skin-toned (red over green over blue) but for the sleeve at the forearm's end.
  EXPECT_TRUE(hand.links[hand.LinkIndex("hand_palm")].visuals.front().rgba.isApprox(
      Eigen::Vector4d(0.87, 0.67, 0.53, 1), 1e-6));
  int sleeve = 0;
  for (const char* link : {"hand_palm", "hand_finger", "hand_thumb"})
    for (const Shape& s : hand.links[hand.LinkIndex(link)].visuals) {
      const Eigen::Vector4d& c = s.rgba;
      if (c.z() > c.x()) {
        ++sleeve;
        continue;
      }
      EXPECT_GT(c.x() - c.y(), 0.1) << link;
      EXPECT_GT(c.y() - c.z(), 0.05) << link;
    }
  EXPECT_EQ(sleeve, 1);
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
    </link>)"),
                                       "<test>");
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

// Each of these once crashed, hung, allocated without bound or loaded as something else.
TEST(UrdfParser, WhatUrdfdomDropsOrAcceptsIsRefused) {
  const std::string two_links =
      "<link name='b'/><joint name='j' type='fixed'><parent link='a'/><child link='b'/></joint>";
  ExpectError(Robot("<link name='a'><inertial><mass value='abc'/><inertia ixx='1' ixy='0' ixz='0' iyy='1' "
                    "iyz='0' izz='1'/></inertial></link>"),
              "Link [a]");
  ExpectError(Robot("<link name='a'><inertial><mass value='nan'/><inertia ixx='1' ixy='0' ixz='0' iyy='1' "
                    "iyz='0' izz='1'/></inertial></link>"),
              "Link [a]");
  ExpectError(Robot("<link name='a'><inertial><mass value='1'/><inertia ixx='nan' ixy='0' ixz='0' iyy='1' "
                    "iyz='0' izz='1'/></inertial></link>"),
              "inertia element ixx");
  ExpectError(Robot("<link name='a'><collision><geometry><box size='0.16 0.14'/></geometry></collision></link>"),
              "Link [a]");
  ExpectError(Robot("<link name='a'><collision><geometry><box/></geometry></collision></link>"), "Link [a]");
  ExpectError(Robot("<link name='a'><visual><geometry><pyramid/></geometry></visual></link>"), "Link [a]");
  ExpectError(Robot("<link name='a'><visual><geometry><sphere radius='nan'/></geometry></visual></link>"), "radius");
  ExpectError(Robot("<link name='a'><visual><geometry><cylinder radius='0.1' length='0'/></geometry></visual></link>"),
              "length");
  ExpectError(
      Robot("<link name='a'/><link name='b'/><joint name='j' type='revolute'><parent link='a'/>"
            "<child link='b'/><axis xyz='0 0 1'/><limit lower='-1' upper='1' effort='1' velocity='-2'/></joint>"),
      "joint 'j' <limit>");
  EXPECT_NO_THROW(ParseUrdf(Robot("<link name='a'/>" + two_links), "ok.urdf"));
}

TEST(UrdfParser, CyclesOfJointsOrMimicsAreRefused) {
  const std::string chain =
      "<link name='a'/><link name='b'/><link name='c'/>"
      "<joint name='ab' type='revolute'><parent link='a'/><child link='b'/><axis xyz='0 0 1'/>"
      "<limit lower='-1' upper='1' effort='1' velocity='1'/>MIMIC_AB</joint>"
      "<joint name='bc' type='revolute'><parent link='b'/><child link='c'/><axis xyz='0 0 1'/>"
      "<limit lower='-1' upper='1' effort='1' velocity='1'/>MIMIC_BC</joint>";
  auto with = [&](const std::string& ab, const std::string& bc, const std::string& extra = "") {
    std::string xml = chain + extra;
    xml.replace(xml.find("MIMIC_AB"), 8, ab);
    xml.replace(xml.find("MIMIC_BC"), 8, bc);
    return Robot(xml);
  };
  EXPECT_NO_THROW(ParseUrdf(with("", "<mimic joint='ab'/>"), "ok.urdf"));
  ExpectError(with("<mimic joint='ab'/>", ""), "mimics itself");
  ExpectError(with("<mimic joint='bc'/>", "<mimic joint='ab'/>"), "mimics itself");
  // A fixed joint from c back to b: a stays the root, b gets a second parent.
  ExpectError(with("", "", "<joint name='cb' type='fixed'><parent link='c'/><child link='b'/></joint>"), "cycle");
  // All the way back to a: no root at all.
  ExpectError(with("", "", "<joint name='ca' type='fixed'><parent link='c'/><child link='a'/></joint>"), "root");
}

// Found by fuzz/urdf_fuzzer.cc (fuzz/corpus/urdf/leak-joint-cycle.urdf): urdfdom's links own
// their children, so its model of a joint cycle owned itself and leaked whenever urdfdom then
// found no single root. The joints are now checked to form a tree before urdfdom parses (the
// sanitizer build, scripts/sanitize.sh, would report a leak here).
TEST(UrdfParser, JointCyclesAreRefusedBeforeUrdfdomBuildsThem) {
  const std::string links = "<link name='a'/><link name='b'/><link name='c'/><link name='d'/>";
  auto fixed = [](const std::string& name, const std::string& parent, const std::string& child) {
    return "<joint name='" + name + "' type='fixed'><parent link='" + parent + "'/><child link='" + child +
           "'/></joint>";
  };
  EXPECT_NO_THROW(ParseUrdf(Robot(links + fixed("ab", "a", "b") + fixed("bc", "b", "c") + fixed("ad", "a", "d")),
                            "ok.urdf"));
  // A second parent that leaves d without one: two roots, on which urdfdom used to leak.
  ExpectError(Robot(links + fixed("ab", "a", "b") + fixed("bc", "b", "c") + fixed("cd", "c", "d") +
                    fixed("db", "d", "b")),
              "link 'b': is the child of joints 'ab' and 'db'");
  ExpectError(Robot(links + fixed("aa", "a", "a")), "link 'a': is its own ancestor (joint 'aa')");
  ExpectError(Robot(links + fixed("bc", "b", "c") + fixed("cd", "c", "d") + fixed("db", "d", "b")),
              "is its own ancestor");
}

TEST(UrdfParser, DeepOrHugeFilesAreRefusedBeforeParsing) {
  std::string deep;
  for (int i = 0; i < 100000; ++i) deep += "<x>";
  for (int i = 0; i < 100000; ++i) deep += "</x>";
  ExpectError(Robot("<link name='a'>" + deep + "</link>"), "nested more than 32 deep");
  std::string many = "<link name='l0'/>";
  for (int i = 1; i <= 3000; ++i)
    many += "<link name='l" + std::to_string(i) + "'/><joint name='j" + std::to_string(i) +
            "' type='fixed'><parent link='l" + std::to_string(i - 1) + "'/><child link='l" + std::to_string(i) +
            "'/></joint>";
  ExpectError(Robot(many), "links");
  // Comments, CDATA and quoted '>' do not count as elements or nesting.
  EXPECT_NO_THROW(ParseUrdf(Robot("<!-- <a><b><c> --><link name='a'><visual name='x>y'><geometry>"
                                  "<sphere radius='0.1'/></geometry></visual></link>"),
                            "ok.urdf"));
}

TEST(UrdfParser, MissingFileIsAnError) { EXPECT_THROW(LoadUrdfFile("/nonexistent/robot.urdf"), UrdfError); }

TEST(UrdfParser, ADeviceIsRefusedBeforeAnythingIsRead) {
  try {
    LoadUrdfFile("/dev/zero");
    ADD_FAILURE() << "/dev/zero loaded";
  } catch (const UrdfError& e) {
    EXPECT_NE(std::string(e.what()).find("/dev/zero: not a regular file"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tts::robots
