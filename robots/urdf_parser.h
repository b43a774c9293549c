#pragma once
// Reads a URDF into a RobotDescription (through urdfdom). Understands revolute, continuous,
// prismatic and fixed joints, <mimic>, and box, sphere, cylinder, capsule and mesh geometry
// (capsule is the common extension <capsule radius length/>, which urdfdom itself does not
// know). Every error is one UrdfError whose message names the file and the element.

#include <stdexcept>
#include <string>

#include "robots/robot_description.h"

namespace tts::robots {

class UrdfError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

RobotDescription LoadUrdfFile(const std::string& path);
// `source` names the text in error messages (a file name, or "<string>").
RobotDescription ParseUrdf(const std::string& xml, const std::string& source);

}  // namespace tts::robots
