#include "robots/robot_description.h"

#include <stdexcept>

namespace tts::robots {
namespace {

template <typename T>
int IndexByName(const std::vector<T>& items, const std::string& name, const char* what, const std::string& robot) {
  for (size_t i = 0; i < items.size(); ++i)
    if (items[i].name == name) return static_cast<int>(i);
  std::string known;
  for (const T& item : items) known += (known.empty() ? "" : ", ") + item.name;
  throw std::out_of_range("robot '" + robot + "' has no " + what + " named '" + name + "' (it has: " + known + ")");
}

}  // namespace

double Volume(const Geometry& g) {
  constexpr double kPi = 3.14159265358979323846;
  switch (g.type) {
    case Geometry::Type::kBox:
      return g.box_size_m.prod();
    case Geometry::Type::kSphere:
      return 4.0 / 3.0 * kPi * g.radius_m * g.radius_m * g.radius_m;
    case Geometry::Type::kCylinder:
      return kPi * g.radius_m * g.radius_m * g.length_m;
    case Geometry::Type::kCapsule:
      return kPi * g.radius_m * g.radius_m * (g.length_m + 4.0 / 3.0 * g.radius_m);
    case Geometry::Type::kMesh:
      return 0.0;
  }
  return 0.0;
}

int RobotDescription::LinkIndex(const std::string& link_name) const {
  return IndexByName(links, link_name, "link", name);
}

int RobotDescription::JointIndex(const std::string& joint_name) const {
  return IndexByName(joints, joint_name, "joint", name);
}

}  // namespace tts::robots
