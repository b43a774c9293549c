#pragma once
// The perception stand-in's grounding of the nouns (ARCHITECTURE §6): which segmentation id
// of the rendered instance masks is which instance name. The names are those of the task's
// relevant pairs (the gripper, the objects, the scale's pans), the same nouns the datasets
// store per demo and the LTP was trained on. The episode runner hands this map to a controller
// whose specs ask for segmentation (Observation::segmentation_labels); the collection records it.

#include <cstdint>
#include <map>
#include <string>

namespace tts::world {
class World;
}
namespace tts::scenarios {
class Task;
}

namespace tts::episode {

// The segmentation id of the gripper: the robot link the relations take as the hand.
uint16_t GripperSegId(const world::World& world);
// The segmentation id of one instance name of the task's relation scene (the gripper, an
// object, or a part with an id of its own such as a pan). Throws std::out_of_range for a name
// the relation scene does not know.
uint16_t InstanceSegId(const world::World& world, const scenarios::Task& task, const std::string& name);
// Every instance of the task's relevant pairs: segmentation id -> name.
std::map<uint16_t, std::string> SegmentationLabels(const world::World& world, const scenarios::Task& task);

}  // namespace tts::episode
