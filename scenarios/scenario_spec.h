#pragma once
// A scenario file (scenarios/settings/*.yaml) as a plain, validated struct: one of the three
// task families of Table I in one setting, with everything an episode draws from. Immutable;
// an episode is a Task made from it and a seed (task.h). docs/scenarios.md is the schema.
//
// Frames and units: world frame (robot base at the origin, table top z = 0, x forward, y to
// the robot's left); metres, kilograms, radians, seconds.

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "robots/cameras/camera_spec.h"
#include "robots/robot_description.h"

namespace tts::scenarios {

enum class Family { kDsb, kSs, kDpp };  // "dsb", "ss", "dpp"
// kHuman: every variation of the family, for human videos (data collection; not a Table I column).
enum class Setting { kSeen, kUnseen, kPerturbed, kHuman };  // "seen", "unseen", "perturbed", "human"
std::string ToString(Family family);
std::string ToString(Setting setting);

// A closed interval [min, max]; a YAML scalar gives min == max.
struct Range {
  double min = 0.0, max = 0.0;
  double Draw(std::mt19937_64* rng) const;  // uniform; min when min == max (no draw)
};
struct IntRange {
  int min = 0, max = 0;
  int Draw(std::mt19937_64* rng) const;  // uniform over min..max; min when min == max
};

// A rectangle of the table top where objects are placed at random (world frame).
struct RegionSpec {
  std::string name;
  Eigen::Vector2d centre_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d size_m = Eigen::Vector2d::Zero();
};

// A free object. Instances are placed upright (after `rpy`) at a random spot and yaw of
// `region`, resting on the table (or, for dsb's built-in regions left_pan / right_pan, on that
// tray's floor), never overlapping another object.
struct ObjectTemplate {
  std::string name;
  std::string label;  // how instructions name it ("red block"); default: name, '_' -> ' '
  robots::Geometry geometry;
  Range mass_kg{0.1, 0.1};  // drawn once per episode (all instances share it)
  Eigen::Vector4d rgba{0.8, 0.8, 0.8, 1.0};
  double friction = -1.0;          // lateral; < 0: the physics default for objects
  double rolling_friction = -1.0;  // < 0: the physics default
  double spinning_friction = -1.0;
  Eigen::Vector3d rpy_rad = Eigen::Vector3d::Zero();       // base orientation (e.g. a lying capsule)
  Range yaw_rad{-0.7853981633974483, 0.7853981633974483};  // random turn about world z
  std::string region;
  // Number of instances, drawn per episode; more than one are named name_1, name_2, ...
  IntRange count{1, 1};
};

// An open box: a floor and four walls, static (mass 0) unless mass > 0.
struct ContainerSpec {
  std::string name;
  std::string label;
  Eigen::Vector2d inner_size_m{0.16, 0.16};  // x, y inside the walls
  double height_m = 0.06;                    // table to rim top
  double wall_m = 0.01;                      // wall and floor thickness
  double mass_kg = 0.0;
  Eigen::Vector4d rgba{0.2, 0.3, 0.8, 1.0};
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();  // centre on the table
  double yaw_rad = 0.0;
};

// DSB's two-pan balance. The beam lies along world y: left_pan at +y (the robot's left),
// right_pan at -y; the hinge axis is world +x through the pivot.
struct BalanceSpec {
  Eigen::Vector2d position_m{0.55, 0.0};  // pivot above this table point
  double pivot_height_m = 0.20;
  double arm_length_m = 0.16;                // pivot to each tray centre, along the beam
  Eigen::Vector2d tray_inner_m{0.16, 0.08};  // tray interior: x (across the beam), y (along)
  double tray_rim_m = 0.025;                 // rim height above the tray floor
  double beam_mass_kg = 1.0;
  double com_below_pivot_m = 0.08;  // centre of mass of the beam below the pivot
  double angular_damping = 0.99;    // Bullet's, per second: settles in ~2 s
  Eigen::Vector4d beam_rgba{0.75, 0.75, 0.78, 1.0};
  Eigen::Vector4d stand_rgba{0.35, 0.35, 0.38, 1.0};
  // (left_pan, level, right_pan) holds while |hinge angle| <= this.
  double level_tolerance_rad = 0.04;
  // Solvability: some subset of `weights` must bring the predicted tilt within
  // margin * level_tolerance_rad (docs/scenarios.md, "DSB solvability").
  double solvable_margin = 0.5;
  std::string frogs;                 // the object template whose instances start in left_pan
  std::vector<std::string> weights;  // the object templates that may go into right_pan
  int max_redraws = 1000;            // masses and counts are redrawn until solvable
};

// SS: stack these bottom to top; one order is drawn per episode.
struct StackingSpec {
  std::vector<std::vector<std::string>> orders;
};

// DPP: one placement is "put `object` into `into`". `object` may list alternatives: one is
// drawn per episode and the others are not put on the table (dpp_unseen's melon substitutes).
struct PlacementSpec {
  std::vector<std::string> alternatives;
  std::string into;
};
struct PickPlaceSpec {
  std::string name;
  std::vector<PlacementSpec> place;
};

enum class TriggerType {
  kTime,           // at t >= time_s
  kTargetGrasped,  // a target (an object the goal moves) is grasped and lifted off its support
  kWeightPlaced,   // dsb: k weights are in right_pan
  kPlaced,         // k of the goal's object relations (on / in) hold
  kGoalHolds,      // the whole goal holds (before it has held for success_hold_s)
};
enum class EffectType {
  kAddFrogs,         // dsb: `count` more frogs dropped into left_pan at free spots
  kRemoveFrogs,      // dsb: `count` frogs taken out of left_pan (the last added first)
  kTakeFromGripper,  // the grasped target put back on the table at a random free spot
};
struct PerturbationSpec {
  std::string name;
  TriggerType trigger = TriggerType::kTime;
  double time_s = 0.0;  // kTime
  int k = 1;            // kWeightPlaced, kPlaced
  EffectType effect = EffectType::kAddFrogs;
  IntRange count{1, 1};  // kAddFrogs, kRemoveFrogs; drawn when the Task is created
  std::string region;    // kTakeFromGripper: where to put it; empty: the object's own region
  // How often it may fire, each time on a new rising edge of its trigger (a time trigger
  // fires once: repeat must be 1).
  int repeat = 1;
};

struct ScenarioSpec {
  std::string source;  // the file it was read from
  std::string name;    // file stem, e.g. "dsb_seen"
  std::string yaml;    // the text it was parsed from (to store or hash with a result)
  Family family = Family::kDsb;
  Setting setting = Setting::kSeen;
  std::string scene = "scenarios/scenes/default.yaml";  // robot, table, physics (its objects unused)
  double time_limit_s = 120.0;
  double success_hold_s = 1.0;  // the goal must hold this long (the runner times it)
  // The scene's camera rig as the scenario's `cameras:` changes it (robots/cameras/camera_rig_yaml.h).
  std::vector<robots::CameraSpec> cameras = robots::DefaultCameraRig(128, 128);
  // Episode i uses seeds[i] if i < seeds.size(), else base_seed + i.
  std::vector<uint64_t> seeds;
  uint64_t base_seed = 0;
  // Placeholders: {order} (ss: labels bottom to top), {placements} (dpp), none for dsb.
  std::string instruction;
  std::vector<RegionSpec> regions;
  std::vector<ObjectTemplate> objects;
  std::vector<ContainerSpec> containers;      // dpp
  BalanceSpec balance;                        // dsb
  StackingSpec stacking;                      // ss
  std::vector<PickPlaceSpec> specifications;  // dpp: one drawn per episode
  std::vector<PerturbationSpec> perturbations;

  uint64_t EpisodeSeed(int episode) const;
  const ObjectTemplate& Object(const std::string& name) const;  // throws std::out_of_range
  const RegionSpec* Region(const std::string& name) const;      // nullptr if none
};

// Reads and validates a scenario file (relative paths: config::ResolveDataPath). Everything
// is checked up front: throws config::ConfigError naming the file, the key path and what was
// expected (unknown keys, wrong types, bad shapes, negative masses, empty stacking orders,
// names that refer to nothing, unknown triggers or effects, ...).
ScenarioSpec LoadScenario(const std::string& path);
// The same from YAML text; `source` names it in messages.
ScenarioSpec ParseScenario(const std::string& yaml, const std::string& source);

}  // namespace tts::scenarios
