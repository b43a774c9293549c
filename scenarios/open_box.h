#pragma once
// DPP's open box: a floor and four walls as one compound object, low enough for the Panda to
// drop objects in from above.

#include "harness/world/world.h"
#include "scenarios/relations.h"
#include "scenarios/scenario_spec.h"

namespace tts::scenarios {

// The box's object frame is at the centre of its bottom face (on the table: z = 0).
world::ObjectSpec MakeOpenBox(const ContainerSpec& spec);
// The box as a container (object index unset).
RelationEntity OpenBoxEntity(const ContainerSpec& spec);

}  // namespace tts::scenarios
