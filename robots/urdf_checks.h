#pragma once
// What a URDF must satisfy beyond what urdfdom checks, so that no file crashes, hangs or
// silently loads as something else: bounded size and nesting (checked on the raw text, before
// any recursive parser sees it), and a description that a simulation can use — finite numbers,
// positive masses and extents, sane limits, and a mimic graph without cycles. Every refusal is
// one UrdfError naming the file, the element and what was expected.

#include <cstddef>
#include <string>

#include "robots/robot_description.h"

namespace tts::robots {

struct UrdfLimits {
  std::size_t max_depth = 32;        // XML elements nested in one another
  std::size_t max_elements = 20000;  // XML elements in the file (the Panda's has ~400)
  std::size_t max_links = 128;       // links of the robot (the Panda and its hand: 13)
};

inline constexpr UrdfLimits kUrdfLimits{};

// Scans the text's tags (comments, CDATA, declarations and quoted attributes skipped).
void CheckXmlShape(const std::string& xml, const std::string& source);

// Every number of every link and joint finite, masses and inertias positive, shapes with
// positive extents, movable joints with a positive velocity limit and lower <= upper, and
// no joint mimicking itself through any chain.
void CheckDescription(const RobotDescription& robot);

}  // namespace tts::robots
