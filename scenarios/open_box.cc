#include "scenarios/open_box.h"

#include "scenarios/geometry.h"

namespace tts::scenarios {

world::ObjectSpec MakeOpenBox(const ContainerSpec& c) {
  world::ObjectSpec box;
  box.name = c.name;
  box.mass_kg = c.mass_kg;
  box.rgba = c.rgba;
  box.pose.translation() << c.position_m.x(), c.position_m.y(), 0.0;
  box.pose.linear() = Eigen::AngleAxisd(c.yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const double w = c.wall_m, h = c.height_m - c.wall_m;  // wall height above the floor
  const Eigen::Vector2d in = c.inner_size_m;
  const Eigen::Vector2d out = in + Eigen::Vector2d::Constant(2 * w);
  box.parts.push_back(BoxPart({out.x(), out.y(), w}, {0, 0, w / 2}, c.rgba));
  box.parts.push_back(BoxPart({out.x(), w, h}, {0, (in.y() + w) / 2, w + h / 2}, c.rgba));
  box.parts.push_back(BoxPart({out.x(), w, h}, {0, -(in.y() + w) / 2, w + h / 2}, c.rgba));
  box.parts.push_back(BoxPart({w, in.y(), h}, {(in.x() + w) / 2, 0, w + h / 2}, c.rgba));
  box.parts.push_back(BoxPart({w, in.y(), h}, {-(in.x() + w) / 2, 0, w + h / 2}, c.rgba));
  return box;
}

RelationEntity OpenBoxEntity(const ContainerSpec& c) {
  RelationEntity e;
  e.name = c.name;
  e.container = true;
  e.object_T_interior.translation() << 0, 0, c.wall_m;
  e.interior_size_m << c.inner_size_m.x(), c.inner_size_m.y(), c.height_m - c.wall_m;
  return e;
}

}  // namespace tts::scenarios
