#pragma once
// What the expert moves next, per goal shape, decided from the true state every time the arm
// is free (so a perturbation is simply a new state to decide from):
// - stacking (x, on, y) chains: each block in order, bottom up, centred on the one below;
// - pick-and-place (x, in, B): each object into its box, at the freest spot of the floor;
// - scale (left_pan, level, right_pan): the subset of weights whose mass best matches the
//   frogs' (masses are privileged ground truth), corrected by the scale's observed response.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "controllers/ground_truth.h"

namespace tts::controllers::expert {

// Where a held object goes.
struct PlaceTarget {
  std::string destination;  // entity the object goes on / into; "" for the table
  Triplet over;             // subgoal while carrying, e.g. (x, over, B)
  Triplet placed;           // subgoal while lowering, e.g. (x, in, B)
  // The object's bottom centre goes to point_world.xy, `clearance_m` above point_world.z
  // (the support surface) where it is released.
  Eigen::Vector3d point_world = Eigen::Vector3d::Zero();
  double clearance_m = 0.008;
  // Wanted heading of the object's long horizontal axis (world yaw), modulo `symmetry_rad`
  // (pi for most objects, pi/2 for square blocks); nullopt: keep the grasp's.
  std::optional<double> heading_rad;
  double symmetry_rad = 3.141592653589793;
  // Wanted TCP yaw (TopDownPose, modulo pi) instead of an object heading: where the fingers
  // must close along a particular direction (across a narrow tray).
  std::optional<double> tcp_yaw_rad;
  // Opening to release to (m); <= 0: 3 cm wider than the held object.
  double release_opening_m = 0.0;
};

struct MoveDecision {
  std::string object;  // to pick
  std::string destination;
  std::string why;  // for the trace
};

class TaskLogic {
 public:
  virtual ~TaskLogic() = default;
  // The next object to move and where; nullopt when nothing is to be done now (the goal holds
  // or the scene is settling).
  virtual std::optional<MoveDecision> Next(const GroundTruth& truth, double t_s) = 0;
  // Where `object` goes for `decision`, from the current state (right before placing).
  virtual std::optional<PlaceTarget> Place(const GroundTruth& truth, const MoveDecision& decision) = 0;
  // Events worth a trace line since the last call ("replan: ..."), then cleared.
  std::vector<std::string> TakeEvents() { return std::move(events_); }

 protected:
  std::vector<std::string> events_;
};

// From the goal's shape; throws std::invalid_argument for a goal it cannot handle.
// `scale_trial`: balancing without going by the masses (ExpertOptions::scale_trial_probability).
std::unique_ptr<TaskLogic> MakeTaskLogic(const std::vector<Triplet>& goal, bool scale_trial = false);

// Logic of each goal shape (task_logic.cc, scale_logic.cc).
std::unique_ptr<TaskLogic> MakeStackingLogic(const std::vector<Triplet>& goal);
std::unique_ptr<TaskLogic> MakePickPlaceLogic(const std::vector<Triplet>& goal);
// `trial`: every weight goes into the pan first; once all are in and the scale has settled (the
// left pan higher), the unneeded ones come out again. Not tried if no order of them keeps clear
// of level on the way and ends clearly over the frogs' mass.
std::unique_ptr<TaskLogic> MakeScaleLogic(const Triplet& goal, bool trial = false);

// A free spot for an object of footprint radius `radius_m` inside the container `box` (world
// box, yaw from its pose) away from `occupants` (their xy): interior assumed `wall_m` inside.
Eigen::Vector2d FreeSpotInContainer(const ObjectTruth& box, double radius_m,
                                    const std::vector<Eigen::Vector2d>& occupants, double wall_m = 0.012);

}  // namespace tts::controllers::expert
