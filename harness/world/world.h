#pragma once
// The simulated world: a Bullet multibody world holding a table, a robot built from its URDF
// and free objects. Immutable description in WorldConfig/ObjectSpec, mutable state here.
// Every body has an entity id, stable for the world's life, which is also the id the
// cameras write into the segmentation image (0 is background).

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "harness/world/physics_config.h"
#include "robots/robot_description.h"
#include "scenarios/scene_state.h"

namespace tts::robots {
class BulletRobot;
}

namespace tts::world {

struct ObjectSpec {
  std::string name;
  robots::Geometry geometry;  // box, sphere, cylinder or capsule, centred on the body frame
  // A compound object (a tray, a bin, a scale beam) instead: its parts, each placed in the
  // object frame with its own colour (Shape::link_T_shape is object_T_part). `geometry` and
  // `rgba` are then unused.
  std::vector<robots::Shape> parts;
  // Optional, one per part: a name makes that part an instance of its own in the
  // segmentation (a scale's pan: floor and rim parts named "left_pan" share an entity id of
  // their own, kind kObjectPart); an empty name, or no list, keeps the object's id.
  std::vector<std::string> part_segments;
  double mass_kg = 0.1;  // 0: static
  // Centre of mass in the object frame; default: the centre of the geometry (for compounds,
  // the volume-weighted centre of the parts).
  std::optional<Eigen::Vector3d> com_m;
  double angular_damping = 0.0;  // Bullet's, per second (a damped hinge's beam)
  Eigen::Vector4d rgba{0.8, 0.2, 0.2, 1.0};
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // world_T_object
  std::optional<ContactMaterial> material;                 // default: physics.object_default
};

// The gripper's links in the robot's URDF, by name: the relations (grasped, over), the
// finger-pad contact material, the eye-in-hand camera and the expert's ground truth find the
// hand through these. Both robots follow panda.urdf's conventions: the hand frame's y is the
// closing axis and z points to the fingertips; a finger link's origin lies on its pad's inner
// face, the pad centred 0.045 m down its z; the TCP is midway between the pads.
struct HandLinks {
  std::string hand = "panda_hand";
  std::string left_finger = "panda_leftfinger";  // on the hand's +y side
  std::string right_finger = "panda_rightfinger";
  std::string tcp = "panda_tcp";
  std::string camera_mount = "panda_hand";  // the eye-in-hand camera's link
};

// The human hand's (robots/human_hand/hand.urdf); the defaults above are the Panda's.
HandLinks HumanHandLinks();

struct WorldConfig {
  PhysicsConfig physics;
  std::string robot_urdf;  // path
  HandLinks hand_links;    // of robot_urdf
  // A robot that is not an arm (the human hand) and is driven by a demonstrator planning for
  // a Panda: the arm (a URDF path) that the ground truth's collision checks pose at the
  // backend's ghost joints, and its hand links. Empty: the robot is that arm itself.
  std::string ghost_arm_urdf;
  HandLinks ghost_arm_hand_links;
  Eigen::Isometry3d world_T_robot_base = Eigen::Isometry3d::Identity();
  // The table top is the plane z = 0 over this extent (centre, size in x and y).
  Eigen::Vector2d table_centre_m{0.35, 0.0};
  Eigen::Vector2d table_size_m{1.4, 1.4};
  double table_thickness_m = 0.05;
  Eigen::Vector4d table_rgba{0.62, 0.50, 0.38, 1.0};
  double floor_z_m = -0.75;  // a floor under the table catches what falls off
  // hand_links.left_finger and right_finger get the finger-pad contact material.
};

enum class EntityKind { kTable, kRobotLink, kObject, kObjectPart };

struct Entity {
  uint16_t id = 0;
  std::string name;  // object name, URDF link name, or "table"
  EntityKind kind = EntityKind::kObject;
  int index = 0;  // object index (also for an object's part) or robot link index
};

// A visual shape in the world frame, as the renderer draws it.
struct VisualShape {
  robots::Geometry geometry;
  Eigen::Isometry3d world_T_shape = Eigen::Isometry3d::Identity();
  Eigen::Vector4d rgba{0.8, 0.8, 0.8, 1.0};
  uint16_t id = 0;
};

class World {
 public:
  // Throws robots::UrdfError / std::invalid_argument on a bad robot.
  explicit World(const WorldConfig& config);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  // Adds a free (or static, mass 0) object; returns its object index.
  int AddObject(const ObjectSpec& spec);

  // Called at the start of every physics step with the step length (robot servos).
  void AddPreStepHook(std::function<void(double dt_s)> hook);
  // Advances one physics step of config().physics.time_step_s.
  void Step();
  double time_s() const { return step_count_ * config_.physics.time_step_s; }
  int64_t step_count() const { return step_count_; }

  const WorldConfig& config() const { return config_; }
  robots::BulletRobot& robot() { return *robot_; }
  const robots::BulletRobot& robot() const { return *robot_; }

  const std::vector<Entity>& entities() const { return entities_; }
  const Entity& EntityById(uint16_t id) const;
  int num_objects() const { return static_cast<int>(objects_.size()); }
  const ObjectSpec& object_spec(int object) const;
  int ObjectIndex(const std::string& name) const;  // throws std::out_of_range
  uint16_t ObjectEntityId(int object) const;
  uint16_t RobotLinkEntityId(int link) const;
  // The id of an object's named part (ObjectSpec::part_segments); nullopt if it has none.
  std::optional<uint16_t> ObjectPartEntityId(int object, const std::string& part) const;

  Eigen::Isometry3d ObjectPose(int object) const;
  Eigen::Vector3d ObjectLinearVelocity(int object) const;
  // Puts an object somewhere at rest, outside the dynamics (scene set-up, scripted
  // perturbations; callers log it).
  void SetObjectPose(int object, const Eigen::Isometry3d& world_T_object);
  // Takes an object out of the world (a scripted perturbation). Its index and entity id stay
  // reserved; it no longer collides, moves or renders.
  void RemoveObject(int object);
  bool ObjectRemoved(int object) const;
  // Pins an object to the world by a hinge through `pivot_world` about `axis_world` (a
  // scale's beam on its stand).
  void AddHinge(int object, const Eigen::Vector3d& pivot_world, const Eigen::Vector3d& axis_world);
  // Angle of that hinge from its pose when it was added (rad, right-handed about the axis).
  double HingeAngle(int object) const;

  // The scene now as plain data (poses, shapes, removed objects, hinge angles and the gripper's
  // hand_links poses): what relations and task conditions are computed from.
  scenarios::SceneState SceneSnapshot() const;

  // Which robot links touch which objects after the last step: (link index into the robot
  // description, object index) for every pair whose contact manifold has a point within 1 mm,
  // sorted. The evaluator's record (the trace's `contacts`), never a controller's input.
  std::vector<std::pair<int, int>> RobotObjectContacts() const;

  // Every visual shape at the current state.
  std::vector<VisualShape> VisualShapes() const;

  // Empty if the state is sane, else why not: non-finite values, an object below the table.
  std::string HealthProblem() const;

 private:
  struct Impl;
  WorldConfig config_;
  std::unique_ptr<Impl> impl_;
  std::unique_ptr<robots::BulletRobot> robot_;
  std::vector<ObjectSpec> objects_;
  std::vector<Eigen::Isometry3d> object_T_com_;  // per object: Bullet's body frame is the COM
  std::vector<bool> removed_;
  std::vector<uint16_t> object_entity_id_;             // per object: its entity id (rendered every frame)
  std::vector<std::vector<uint16_t>> part_entity_id_;  // per object, per part: the id it renders with
  std::vector<Entity> entities_;
  std::vector<std::function<void(double)>> pre_step_hooks_;
  int64_t step_count_ = 0;
};

}  // namespace tts::world
