#include "harness/episode/segmentation_labels.h"

#include "common/relations/vocabulary.h"
#include "harness/world/world.h"
#include "robots/bullet/bullet_robot.h"
#include "scenarios/relations.h"
#include "scenarios/task.h"

namespace tts::episode {

uint16_t GripperSegId(const world::World& world) {
  const std::string& hand = world.config().hand_links.hand;
  return world.RobotLinkEntityId(world.robot().description().LinkIndex(hand));
}

uint16_t InstanceSegId(const world::World& world, const scenarios::Task& task, const std::string& name) {
  if (name == relations::kGripper) return GripperSegId(world);
  const scenarios::RelationEntity& e = task.relation_scene().Get(name);
  // A part with its own segmentation id (a scale's pan) is its pixels; otherwise the object's.
  if (const std::optional<uint16_t> part = world.ObjectPartEntityId(e.object, name)) return *part;
  return world.ObjectEntityId(e.object);
}

std::map<uint16_t, std::string> SegmentationLabels(const world::World& world, const scenarios::Task& task) {
  // As the datasets' label maps are read (LabelMapOf): in the pairs' order, a later name of
  // the same id wins.
  std::map<uint16_t, std::string> labels;
  for (const auto& [x, y] : task.relevant_pairs()) {
    for (const std::string& name : {x, y}) labels[InstanceSegId(world, task, name)] = name;
  }
  return labels;
}

}  // namespace tts::episode
