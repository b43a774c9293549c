#pragma once
// Who acts in the simulated world: the Franka Panda (the robot the controllers run on), or a
// free-floating human hand moved along a demonstrator's motions (robots/human_hand/hand.urdf,
// robots/sim/human_hand_backend.h) for human demonstrations.

#include <stdexcept>
#include <string>

namespace tts::rig {

enum class Embodiment { kRobot, kHuman };

inline std::string ToString(Embodiment e) { return e == Embodiment::kHuman ? "human" : "robot"; }

// "robot" or "human"; throws std::invalid_argument naming what came otherwise.
inline Embodiment EmbodimentFromString(const std::string& name) {
  if (name == "robot") return Embodiment::kRobot;
  if (name == "human") return Embodiment::kHuman;
  throw std::invalid_argument("embodiment: expected 'robot' or 'human', got '" + name + "'");
}

}  // namespace tts::rig
