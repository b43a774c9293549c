#include "robots/urdf_parser.h"

#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include "common/config/text_file.h"
#include "common/config/yaml_config.h"
#include "robots/urdf_checks.h"

namespace tts::robots {
namespace {

// Collects urdfdom's console_bridge messages while one parse runs, so that they end up in
// the exception rather than on stderr.
class MessageCollector final : public console_bridge::OutputHandler {
 public:
  MessageCollector() { console_bridge::useOutputHandler(this); }
  ~MessageCollector() override { console_bridge::restorePreviousOutputHandler(); }
  MessageCollector(const MessageCollector&) = delete;
  MessageCollector& operator=(const MessageCollector&) = delete;

  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) messages_ += (messages_.empty() ? "" : "; ") + text;
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) errors_ = true;
  }
  const std::string& messages() const { return messages_; }
  // urdfdom logs an error and goes on when it cannot read an element (a mass of "abc" loads as 0).
  bool errors() const { return errors_; }

 private:
  std::string messages_;
  bool errors_ = false;
};

// (link name, "visual"|"collision", index among that link's elements of that kind)
using ShapeKey = std::tuple<std::string, std::string, int>;

// How many <inertial>, <visual> and <collision> elements a link has in the file, to notice
// when urdfdom drops one it could not parse (it logs and goes on).
struct ElementCounts {
  int inertial = 0, visual = 0, collision = 0;
};

std::string Where(const std::string& source, const std::string& element) { return source + ": " + element + ": "; }

// The joints must make a tree before urdfdom sees them: its links own their children by
// shared_ptr, so a cycle (or a second parent, which urdfdom turns into one) builds a model that
// owns itself, and when urdfdom then finds no single root it drops the model unfreed (found by
// fuzz/urdf_fuzzer.cc). Joints without both links are left to urdfdom to refuse.
void CheckJointTree(const TiXmlElement* robot, const std::string& source) {
  std::map<std::string, std::string> parent_of, joint_of;  // by child link: its parent link, its joint
  for (const TiXmlElement* joint = robot->FirstChildElement("joint"); joint;
       joint = joint->NextSiblingElement("joint")) {
    const TiXmlElement* parent = joint->FirstChildElement("parent");
    const TiXmlElement* child = joint->FirstChildElement("child");
    const char* parent_link = parent ? parent->Attribute("link") : nullptr;
    const char* child_link = child ? child->Attribute("link") : nullptr;
    if (!parent_link || !child_link) continue;
    const char* name = joint->Attribute("name");
    if (!parent_of.emplace(child_link, parent_link).second)
      throw UrdfError(Where(source, std::string("link '") + child_link + "'") + "is the child of joints '" +
                      joint_of[child_link] + "' and '" + (name ? name : "") +
                      "': the joints must form a tree (one parent per link, no cycle)");
    joint_of[child_link] = name ? name : "";
  }
  // One parent each: walk up from every link; meeting the walk itself is a cycle. Links known
  // to lead to a root are not walked again, so this is linear.
  std::map<std::string, int> state;  // 1: on the current walk, 2: leads to a root
  for (const auto& entry : parent_of) {
    std::vector<std::string> walk;
    for (std::string at = entry.first;;) {
      int& s = state[at];
      if (s == 2) break;
      if (s == 1)
        throw UrdfError(Where(source, "link '" + at + "'") + "is its own ancestor (joint '" + joint_of[at] +
                        "'): the joints form a cycle, not a tree with one root");
      s = 1;
      walk.push_back(at);
      const auto up = parent_of.find(at);
      if (up == parent_of.end()) break;
      at = up->second;
    }
    for (const std::string& link : walk) state[link] = 2;
  }
}

// urdfdom does not know <capsule>. Rewrite each into a <cylinder> of the same radius and
// length for urdfdom, and remember where they were so the shapes can be turned back.
std::string RewriteCapsules(const std::string& xml, const std::string& source, std::set<ShapeKey>* capsules,
                            std::map<std::string, ElementCounts>* counts) {
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  if (doc.Error())
    throw UrdfError(source + ": not well-formed XML at line " + std::to_string(doc.ErrorRow()) + ": " +
                    doc.ErrorDesc());
  TiXmlElement* robot = doc.RootElement();
  if (!robot || std::string(robot->Value()) != "robot") throw UrdfError(source + ": the root element must be <robot>");
  CheckJointTree(robot, source);
  for (TiXmlElement* link = robot->FirstChildElement("link"); link; link = link->NextSiblingElement("link")) {
    const char* link_name = link->Attribute("name");
    ElementCounts& count = (*counts)[link_name ? link_name : ""];
    for (TiXmlElement* e = link->FirstChildElement("inertial"); e; e = e->NextSiblingElement("inertial"))
      ++count.inertial;
    for (TiXmlElement* e = link->FirstChildElement("visual"); e; e = e->NextSiblingElement("visual")) ++count.visual;
    for (TiXmlElement* e = link->FirstChildElement("collision"); e; e = e->NextSiblingElement("collision"))
      ++count.collision;
    for (const char* kind : {"visual", "collision"}) {
      int index = 0;
      for (TiXmlElement* e = link->FirstChildElement(kind); e; e = e->NextSiblingElement(kind), ++index) {
        TiXmlElement* geometry = e->FirstChildElement("geometry");
        TiXmlElement* capsule = geometry ? geometry->FirstChildElement("capsule") : nullptr;
        if (!capsule) continue;
        capsule->SetValue("cylinder");
        capsules->emplace(link_name ? link_name : "", kind, index);
      }
    }
  }
  TiXmlPrinter printer;
  doc.Accept(&printer);
  return printer.CStr();
}

Eigen::Isometry3d ToIsometry(const urdf::Pose& pose) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() << pose.position.x, pose.position.y, pose.position.z;
  t.linear() = Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  return t;
}

Geometry ToGeometry(const urdf::Geometry& g, bool is_capsule) {
  Geometry out;
  switch (g.type) {
    case urdf::Geometry::BOX: {
      const auto& box = static_cast<const urdf::Box&>(g);
      out.type = Geometry::Type::kBox;
      out.box_size_m << box.dim.x, box.dim.y, box.dim.z;
      break;
    }
    case urdf::Geometry::SPHERE:
      out.type = Geometry::Type::kSphere;
      out.radius_m = static_cast<const urdf::Sphere&>(g).radius;
      break;
    case urdf::Geometry::CYLINDER: {
      const auto& cylinder = static_cast<const urdf::Cylinder&>(g);
      out.type = is_capsule ? Geometry::Type::kCapsule : Geometry::Type::kCylinder;
      out.radius_m = cylinder.radius;
      out.length_m = cylinder.length;
      break;
    }
    case urdf::Geometry::MESH: {
      const auto& mesh = static_cast<const urdf::Mesh&>(g);
      out.type = Geometry::Type::kMesh;
      out.mesh_file = mesh.filename;
      out.mesh_scale << mesh.scale.x, mesh.scale.y, mesh.scale.z;
      break;
    }
  }
  return out;
}

Link ToLink(const urdf::Link& in, const std::string& source, const std::set<ShapeKey>& capsules) {
  Link link;
  link.name = in.name;
  if (in.inertial) {
    const urdf::Inertial& i = *in.inertial;
    link.inertial.mass_kg = i.mass;
    link.inertial.link_T_com = ToIsometry(i.origin);
    link.inertial.inertia_com << i.ixx, i.ixy, i.ixz, i.ixy, i.iyy, i.iyz, i.ixz, i.iyz, i.izz;
  }
  for (size_t k = 0; k < in.visual_array.size(); ++k) {
    const urdf::Visual& v = *in.visual_array[k];
    if (!v.geometry)
      throw UrdfError(Where(source, "link '" + in.name + "' <visual> " + std::to_string(k)) + "no <geometry>");
    Shape shape;
    shape.geometry = ToGeometry(*v.geometry, capsules.count({in.name, "visual", k}) > 0);
    shape.link_T_shape = ToIsometry(v.origin);
    if (v.material) {
      const urdf::Color& c = v.material->color;
      shape.rgba << c.r, c.g, c.b, c.a;
    }
    link.visuals.push_back(shape);
  }
  for (size_t k = 0; k < in.collision_array.size(); ++k) {
    const urdf::Collision& c = *in.collision_array[k];
    if (!c.geometry)
      throw UrdfError(Where(source, "link '" + in.name + "' <collision> " + std::to_string(k)) + "no <geometry>");
    Shape shape;
    shape.geometry = ToGeometry(*c.geometry, capsules.count({in.name, "collision", k}) > 0);
    shape.link_T_shape = ToIsometry(c.origin);
    link.collisions.push_back(shape);
  }
  return link;
}

Joint ToJoint(const urdf::Joint& in, const std::string& source) {
  const std::string where = Where(source, "joint '" + in.name + "'");
  Joint joint;
  joint.name = in.name;
  joint.parent_T_joint = ToIsometry(in.parent_to_joint_origin_transform);
  switch (in.type) {
    case urdf::Joint::FIXED:
      joint.type = JointType::kFixed;
      break;
    case urdf::Joint::REVOLUTE:
      joint.type = JointType::kRevolute;
      break;
    case urdf::Joint::CONTINUOUS:
      joint.type = JointType::kContinuous;
      break;
    case urdf::Joint::PRISMATIC:
      joint.type = JointType::kPrismatic;
      break;
    default:
      throw UrdfError(where + "type must be revolute, continuous, prismatic or fixed");
  }
  if (joint.movable()) {
    Eigen::Vector3d axis(in.axis.x, in.axis.y, in.axis.z);
    if (axis.norm() < 1e-9) throw UrdfError(where + "<axis xyz> must not be zero");
    joint.axis = axis.normalized();
  }
  if (in.limits) {
    joint.lower = in.limits->lower;
    joint.upper = in.limits->upper;
    joint.max_velocity = in.limits->velocity;
    joint.max_effort = in.limits->effort;
    if (joint.type != JointType::kContinuous && joint.movable() && joint.lower > joint.upper)
      throw UrdfError(where + "<limit> lower " + std::to_string(joint.lower) + " is above upper " +
                      std::to_string(joint.upper));
  }
  if (in.dynamics) {
    joint.damping = in.dynamics->damping;
    joint.friction = in.dynamics->friction;
  }
  return joint;
}

}  // namespace

RobotDescription ParseUrdf(const std::string& xml, const std::string& source) {
  CheckXmlShape(xml, source);
  std::set<ShapeKey> capsules;
  std::map<std::string, ElementCounts> counts;
  const std::string rewritten = RewriteCapsules(xml, source, &capsules, &counts);

  urdf::ModelInterfaceSharedPtr model;
  std::string messages;
  bool errors = false;
  {
    MessageCollector collector;
    model = urdf::parseURDF(rewritten);
    messages = collector.messages();
    errors = collector.errors();
  }
  if (!model || errors) throw UrdfError(source + ": invalid URDF: " + messages);

  RobotDescription robot;
  robot.name = model->getName();
  robot.source = source;
  // Breadth-first from the root, so parents come before children.
  std::map<std::string, int> link_index;
  std::vector<urdf::LinkConstSharedPtr> queue{model->getRoot()};
  for (size_t head = 0; head < queue.size(); ++head) {
    const urdf::Link& in = *queue[head];
    if (link_index.count(in.name))
      throw UrdfError(Where(source, "link '" + in.name + "'") + "reached twice from the root: the joints form a cycle");
    if (link_index.size() >= kUrdfLimits.max_links)
      throw UrdfError(source + ": more than " + std::to_string(kUrdfLimits.max_links) +
                      " links (the limit in robots/urdf_checks.h)");
    const ElementCounts& count = counts[in.name];
    if (count.inertial != (in.inertial ? 1 : 0) || count.visual != static_cast<int>(in.visual_array.size()) ||
        count.collision != static_cast<int>(in.collision_array.size()))
      throw UrdfError(Where(source, "link '" + in.name + "'") +
                      "an <inertial>, <visual> or <collision> element could not be read" +
                      (messages.empty() ? std::string() : " (" + messages + ")"));
    link_index[in.name] = static_cast<int>(robot.links.size());
    robot.links.push_back(ToLink(in, source, capsules));
    if (in.parent_joint) {
      Joint joint = ToJoint(*in.parent_joint, source);
      const auto parent = link_index.find(in.parent_joint->parent_link_name);
      if (parent == link_index.end())  // urdfdom keeps the last of several parents
        throw UrdfError(Where(source, "link '" + in.name + "'") +
                        "is the child of more than one joint: the joints form a cycle, not a tree");
      joint.parent_link = parent->second;
      joint.child_link = link_index.at(in.name);
      robot.links.back().parent_joint = static_cast<int>(robot.joints.size());
      robot.joints.push_back(joint);
    }
    for (const auto& child : in.child_links) queue.push_back(child);
  }
  // Mimic references by index, now that every joint has one.
  for (const auto& [name, in] : model->joints_) {
    if (!in->mimic) continue;
    Joint& joint = robot.joints[robot.JointIndex(name)];
    JointMimic mimic;
    try {
      mimic.joint = robot.JointIndex(in->mimic->joint_name);
    } catch (const std::out_of_range&) {
      throw UrdfError(Where(source, "joint '" + name + "' <mimic>") + "names unknown joint '" + in->mimic->joint_name +
                      "'");
    }
    mimic.multiplier = in->mimic->multiplier;
    mimic.offset = in->mimic->offset;
    joint.mimic = mimic;
  }
  CheckDescription(robot);
  return robot;
}

RobotDescription LoadUrdfFile(const std::string& path) {
  std::string text;
  try {
    text = config::ReadTextFile(path);
  } catch (const config::ConfigError& e) {
    throw UrdfError(e.what());
  }
  return ParseUrdf(text, path);
}

}  // namespace tts::robots
