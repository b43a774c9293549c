#include "robots/urdf_checks.h"

#include <cmath>
#include <vector>

#include "robots/urdf_parser.h"

namespace tts::robots {
namespace {

[[noreturn]] void Refuse(const std::string& source, const std::string& element, const std::string& expected) {
  throw UrdfError(source + ": " + element + ": " + expected);
}

bool Finite(const Eigen::Isometry3d& t) { return t.matrix().allFinite(); }

void CheckGeometry(const Geometry& g, const std::string& source, const std::string& element) {
  switch (g.type) {
    case Geometry::Type::kBox:
      if (!g.box_size_m.allFinite() || !(g.box_size_m.minCoeff() > 0))
        Refuse(source, element, "<box size> must be three positive finite lengths");
      break;
    case Geometry::Type::kSphere:
      if (!std::isfinite(g.radius_m) || !(g.radius_m > 0)) Refuse(source, element, "<sphere radius> must be positive");
      break;
    case Geometry::Type::kCylinder:
    case Geometry::Type::kCapsule:
      if (!std::isfinite(g.radius_m) || !(g.radius_m > 0))
        Refuse(source, element, "the radius must be a positive finite length");
      // A capsule of length 0 is a sphere; a cylinder of length 0 is nothing.
      if (!std::isfinite(g.length_m) || !(g.type == Geometry::Type::kCapsule ? g.length_m >= 0 : g.length_m > 0))
        Refuse(source, element,
               g.type == Geometry::Type::kCapsule ? "the length must be finite and >= 0"
                                                  : "the length must be a positive finite length");
      break;
    case Geometry::Type::kMesh:
      if (g.mesh_file.empty()) Refuse(source, element, "<mesh filename> must not be empty");
      if (!g.mesh_scale.allFinite() || !(g.mesh_scale.minCoeff() > 0))
        Refuse(source, element, "<mesh scale> must be three positive finite factors");
      break;
  }
}

void CheckLink(const Link& link, const std::string& source) {
  const std::string where = "link '" + link.name + "'";
  const Inertial& in = link.inertial;
  if (!std::isfinite(in.mass_kg) || in.mass_kg < 0)
    Refuse(source, where + " <inertial>", "<mass value> must be a finite mass >= 0 kg");
  if (!Finite(in.link_T_com) || !in.inertia_com.allFinite())
    Refuse(source, where + " <inertial>", "<origin> and <inertia> must be finite");
  if (in.mass_kg > 0 && !(in.inertia_com.diagonal().minCoeff() > 0))
    Refuse(source, where + " <inertial>", "<inertia> ixx, iyy, izz must be positive for a link with mass");
  for (const auto* shapes : {&link.visuals, &link.collisions})
    for (size_t k = 0; k < shapes->size(); ++k) {
      const std::string element =
          where + (shapes == &link.visuals ? " <visual> " : " <collision> ") + std::to_string(k);
      if (!Finite((*shapes)[k].link_T_shape)) Refuse(source, element, "<origin> must be finite");
      CheckGeometry((*shapes)[k].geometry, source, element);
    }
}

void CheckJoint(const Joint& joint, const std::string& source) {
  const std::string where = "joint '" + joint.name + "'";
  if (!Finite(joint.parent_T_joint)) Refuse(source, where + " <origin>", "xyz and rpy must be finite");
  if (!joint.axis.allFinite()) Refuse(source, where + " <axis>", "xyz must be finite");
  const double numbers[] = {joint.lower,      joint.upper,   joint.max_velocity,
                            joint.max_effort, joint.damping, joint.friction};
  for (double v : numbers)
    if (!std::isfinite(v)) Refuse(source, where + " <limit>/<dynamics>", "every value must be finite");
  if (joint.max_velocity < 0 || joint.max_effort < 0)
    Refuse(source, where + " <limit>", "velocity and effort must be >= 0");
  if (joint.damping < 0 || joint.friction < 0)
    Refuse(source, where + " <dynamics>", "damping and friction must be >= 0");
  if (joint.mimic && (!std::isfinite(joint.mimic->multiplier) || !std::isfinite(joint.mimic->offset)))
    Refuse(source, where + " <mimic>", "multiplier and offset must be finite");
}

}  // namespace

void CheckXmlShape(const std::string& xml, const std::string& source) {
  size_t depth = 0, elements = 0;
  auto skip_to = [&](size_t from, const char* end) {
    const size_t at = xml.find(end, from);
    return at == std::string::npos ? xml.size() : at + std::char_traits<char>::length(end);
  };
  for (size_t i = xml.find('<'); i < xml.size(); i = xml.find('<', i)) {
    if (xml.compare(i, 4, "<!--") == 0) {
      i = skip_to(i + 4, "-->");
    } else if (xml.compare(i, 9, "<![CDATA[") == 0) {
      i = skip_to(i + 9, "]]>");
    } else if (xml.compare(i, 2, "<?") == 0) {
      i = skip_to(i + 2, "?>");
    } else if (xml.compare(i, 2, "<!") == 0) {
      i = skip_to(i + 2, ">");
    } else if (xml.compare(i, 2, "</") == 0) {
      if (depth > 0) --depth;
      i = skip_to(i + 2, ">");
    } else {
      // An opening tag: find its '>' outside quoted attribute values.
      size_t j = i + 1;
      char quote = 0;
      for (; j < xml.size(); ++j) {
        if (quote) {
          if (xml[j] == quote) quote = 0;
        } else if (xml[j] == '"' || xml[j] == '\'') {
          quote = xml[j];
        } else if (xml[j] == '>') {
          break;
        }
      }
      const bool self_closing = j < xml.size() && j > i + 1 && xml[j - 1] == '/';
      if (++elements > kUrdfLimits.max_elements)
        throw UrdfError(source + ": more than " + std::to_string(kUrdfLimits.max_elements) +
                        " XML elements (the limit in robots/urdf_checks.h)");
      if (!self_closing && ++depth > kUrdfLimits.max_depth)
        throw UrdfError(source + ": XML elements nested more than " + std::to_string(kUrdfLimits.max_depth) +
                        " deep (the limit in robots/urdf_checks.h)");
      i = j + 1;
    }
  }
}

void CheckDescription(const RobotDescription& robot) {
  const std::string& source = robot.source;
  if (robot.links.size() > kUrdfLimits.max_links)
    throw UrdfError(source + ": " + std::to_string(robot.links.size()) + " links, more than the " +
                    std::to_string(kUrdfLimits.max_links) + " allowed (robots/urdf_checks.h)");
  for (const Link& link : robot.links) CheckLink(link, source);
  for (const Joint& joint : robot.joints) CheckJoint(joint, source);
  // Mimic chains end at a joint that mimics nothing: following them from any joint must not
  // come back to a joint already seen.
  for (size_t start = 0; start < robot.joints.size(); ++start) {
    std::vector<bool> seen(robot.joints.size(), false);
    for (int j = static_cast<int>(start); robot.joints[j].mimic; j = robot.joints[j].mimic->joint) {
      seen[j] = true;
      const int next = robot.joints[j].mimic->joint;
      if (seen[next])
        throw UrdfError(source + ": joint '" + robot.joints[start].name + "' <mimic>: joint '" +
                        robot.joints[next].name + "' mimics itself through a chain of mimics (" + robot.joints[j].name +
                        " -> " + robot.joints[next].name + ")");
    }
  }
}

}  // namespace tts::robots
