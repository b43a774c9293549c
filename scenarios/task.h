#pragma once
// One episode of a scenario: made from (ScenarioSpec, seed), it draws everything random up
// front, builds the objects into a world, and is what the runner and the evaluator ask about
// the true state: the goal, the true relation table, success, and scripted perturbations.
//
// Seeding: all randomness comes from one std::mt19937_64 seeded with the episode seed. The
// constructor draws, in this order: (1) the family's choice (ss: the stacking order; dpp: the
// specification, then one alternative per placement); (2) for each object template in file
// order, except dsb's frogs and weights, its count and then its mass; (3) dsb only: the frog
// count, the frog mass, the weights' masses and the perturbations' counts, redrawn together
// until the episode is solvable; (4) the placements: dsb's frog slot order first, then per
// object in file order (instances in order) a yaw and an x, y per try (a frog: its yaw, in its
// slot), the whole placement redrawn if something does not fit. A second
// generator, seeded with the next draw of the first, serves the draws made while the episode
// runs (where Perturb puts things). Same spec + seed + same sequence of states: same episode.

#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "common/relations/triplet.h"
#include "harness/world/scene_config.h"
#include "harness/world/world.h"
#include "scenarios/relations.h"
#include "scenarios/scenario_spec.h"
#include "scenarios/scene_state.h"

namespace tts::scenarios {

// A perturbation that fired: everything the trace needs.
struct PerturbationEvent {
  double t_s = 0.0;
  std::string name;                                // the perturbation's name in the scenario file
  std::string trigger;                             // e.g. "time 20.0 s", "target_grasped (potato)", "weight_placed k=1"
  std::string effect;                              // "add_frogs", "remove_frogs", "take_from_gripper"
  std::string description;                         // human-readable, e.g. "added 2 frogs to left_pan (now 6)"
  std::vector<std::string> added, removed, moved;  // object names
  bool complete = false;  // the effect happened in full (every frog it asked for, the object moved)
};

// How much of a scenario's perturbation an episode saw: every firing it may have
// (PerturbationSpec::repeat), each in full; some of that; or none.
enum class Realized { kFull, kPartial, kNone };
std::string ToString(Realized realized);  // "full" | "partial" | "none"

struct PerturbationOutcome {
  std::string name;
  Realized realized = Realized::kNone;
  int expected_firings = 1;
  int firings = 0;
  int complete_firings = 0;
  std::vector<std::string> what;  // each firing's description
};

// An object of the episode: what Build adds, with its role.
struct TaskObject {
  enum class Role { kFixture, kTarget, kFrog, kDistractor };
  world::ObjectSpec spec;  // spec.pose is the initial pose
  Role role = Role::kDistractor;
  std::string region;  // where it was placed (empty for fixtures)
  std::string label;   // how the instruction names it
  std::string kind;    // the object template it is an instance of (empty for fixtures)
};

// DSB's balance as built (for the expert and tests). left_pan at +y.
struct BalanceInfo {
  std::string beam = "scale_beam", stand = "scale_stand";
  Eigen::Vector3d pivot_world = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis_world = Eigen::Vector3d::UnitX();  // angle > 0 raises left_pan
  double level_tolerance_rad = 0.04;
  double frog_mass_kg = 0.0;                            // each frog
  std::vector<std::pair<std::string, double>> weights;  // name, mass (kg)
  std::vector<std::string> balancing_subset;            // weights that balance the initial frogs
};

class Task {
 public:
  // Draws the episode. Throws config::ConfigError (naming the scenario file) if no solvable
  // or placeable episode can be drawn (e.g. a region too small for its objects).
  Task(const ScenarioSpec& spec, uint64_t seed);
  ~Task();
  Task(const Task&) = delete;
  Task& operator=(const Task&) = delete;

  const ScenarioSpec& spec() const { return spec_; }
  uint64_t seed() const { return seed_; }

  // Robot, table, physics and camera size of the episode (the scenario's scene file with the
  // scenario's camera size); `objects` is empty: Build adds them.
  const world::SceneConfig& scene() const { return scene_; }
  // Adds every object (and the balance's hinge) to a fresh world that has none yet.
  void Build(world::World* world);

  const std::string& instruction() const { return instruction_; }
  // The goal as triplets; success is all of them holding for spec().success_hold_s (GoalHolds;
  // balancing also needs a weight in the right pan).
  const std::vector<relations::Triplet>& goal() const { return goal_; }
  // Ordered pairs (x, y) whose relation TrueRelations reports, in a fixed order.
  const std::vector<std::pair<std::string, std::string>>& relevant_pairs() const { return pairs_; }
  // (x, CurrentRelation(x, y), y) for every relevant pair, in that order, in the scene `state`
  // (world::World::SceneSnapshot of the world Build filled, or the same from recorded poses).
  std::vector<relations::Triplet> TrueRelations(const SceneState& state) const;
  bool GoalHolds(const SceneState& state) const;
  double time_limit_s() const { return spec_.time_limit_s; }

  // Called by the runner every control step with the episode time. Checks each perturbation's
  // trigger on the true state (a rising edge), applies the effects through World (scripted
  // moves outside the dynamics: AddObject / RemoveObject / SetObjectPose) and returns what
  // fired (empty mostly). Keeps the episode solvable (dsb frog counts are checked up front).
  std::vector<PerturbationEvent> Perturb(world::World* world, double t_s);
  // Every perturbation of the scenario as realized so far (at the end of an episode: for its
  // result record).
  std::vector<PerturbationOutcome> PerturbationOutcomes() const;

  // What the relations are about (entities, containers and their interiors, the scale).
  const RelationScene& relation_scene() const { return relation_scene_; }
  // The objects Build adds, in order (then any that perturbations add, as they are added).
  const std::vector<TaskObject>& objects() const { return objects_; }
  // Names of the objects the goal asks to move (dsb: the weights; ss: the blocks; dpp: the
  // drawn specification's objects).
  const std::vector<std::string>& targets() const { return targets_; }
  // dsb only (null otherwise).
  const BalanceInfo* balance() const { return balance_.get(); }
  // ss: the drawn order, bottom to top; dpp: the drawn specification's name.
  const std::vector<std::string>& stacking_order() const { return stacking_order_; }
  const std::string& specification() const { return specification_; }

 private:
  ScenarioSpec spec_;
  uint64_t seed_;
  std::mt19937_64 rng_;          // the episode's set-up draws
  std::mt19937_64 runtime_rng_;  // draws while the episode runs
  world::SceneConfig scene_;
  std::string instruction_;
  std::vector<relations::Triplet> goal_;
  std::vector<std::pair<std::string, std::string>> pairs_;
  RelationScene relation_scene_;
  std::vector<TaskObject> objects_;
  std::vector<std::string> targets_;
  std::unique_ptr<BalanceInfo> balance_;
  std::vector<std::string> stacking_order_;
  std::string specification_;

  // Perturbation state.
  struct PerturbationState {
    int fired = 0;
    int complete_firings = 0;
    bool checked = false;  // the trigger was evaluated at least once
    bool was_triggered = false;
    int count = 0;  // drawn frog count for add/remove
    std::vector<std::string> what;
  };
  struct Trigger {
    bool on = false;
    std::string text;  // for the trace, e.g. "time 6.0 s"
    int object = -1;   // kTargetGrasped: the grasped target
  };
  Trigger EvaluateTrigger(const PerturbationSpec& p, const SceneState& state, double t_s) const;
  // Applies p's effect (`count`: the drawn frog count) for a trigger that fired at t_s: what
  // happened, for the trace.
  PerturbationEvent ApplyEffect(world::World* world, const PerturbationSpec& p, int count, const Trigger& trigger,
                                double t_s);
  void AddFrogs(world::World* world, int count, PerturbationEvent* e);
  void RemoveFrogs(world::World* world, int count, PerturbationEvent* e);
  void TakeFromGripper(world::World* world, const PerturbationSpec& p, int grasped, PerturbationEvent* e);
  int FrogsPresent(const world::World& world) const;
  std::vector<PerturbationState> perturbation_state_;
  int next_frog_number_ = 0;
  bool built_ = false;
  world::World* world_ = nullptr;

  friend class TaskBuilder;  // draws the episode into these members (task.cc)
};

}  // namespace tts::scenarios
