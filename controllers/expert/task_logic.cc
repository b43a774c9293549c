#include "controllers/expert/task_logic.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "controllers/expert/scene_geometry.h"

namespace tts::controllers::expert {
namespace {

double Heading(const ObjectTruth& o) {
  const Footprint f = HorizontalFootprint(o);
  return std::atan2(f.axis.y(), f.axis.x());
}

// (x, on, y) chains, bottom up.
class StackingLogic final : public TaskLogic {
 public:
  explicit StackingLogic(std::vector<Triplet> goal) : goal_(std::move(goal)) {
    // Order the triplets bottom up: the first is the one whose support is no triplet's subject.
    std::vector<Triplet> rest = goal_, ordered;
    std::string below;
    for (const Triplet& t : rest) {
      bool supported = false;
      for (const Triplet& u : rest) supported |= u.subject == t.object;
      if (!supported) below = t.object;
    }
    while (!rest.empty()) {
      auto it = std::find_if(rest.begin(), rest.end(), [&](const Triplet& t) { return t.object == below; });
      if (it == rest.end()) {
        ordered.insert(ordered.end(), rest.begin(), rest.end());
        break;
      }
      ordered.push_back(*it);
      below = it->subject;
      rest.erase(it);
    }
    goal_ = ordered;
  }

  std::optional<MoveDecision> Next(const GroundTruth& truth, double) override {
    const std::vector<Triplet> now = truth.Relations();
    for (const Triplet& t : goal_) {
      if (HasTriplet(now, t)) continue;
      return MoveDecision{t.subject, t.object, "stack " + t.ToString()};
    }
    return std::nullopt;
  }

  std::optional<PlaceTarget> Place(const GroundTruth& truth, const MoveDecision& d) override {
    const ObjectTruth support = truth.Object(d.destination);
    const Box3 box = WorldBox(support);
    PlaceTarget p;
    p.destination = d.destination;
    p.over = {d.object, "over", d.destination};
    p.placed = {d.object, "on", d.destination};
    p.point_world << support.world_T_object.translation().head<2>(), box.max.z();
    p.clearance_m = 0.006;
    p.heading_rad = Heading(support);
    p.symmetry_rad = M_PI / 2;
    return p;
  }

 private:
  std::vector<Triplet> goal_;
};

// (x, in, B): in goal order.
class PickPlaceLogic final : public TaskLogic {
 public:
  explicit PickPlaceLogic(std::vector<Triplet> goal) : goal_(std::move(goal)) {}

  std::optional<MoveDecision> Next(const GroundTruth& truth, double) override {
    const std::vector<Triplet> now = truth.Relations();
    for (const Triplet& t : goal_) {
      if (HasTriplet(now, t)) continue;
      return MoveDecision{t.subject, t.object, "put " + t.ToString()};
    }
    return std::nullopt;
  }

  std::optional<PlaceTarget> Place(const GroundTruth& truth, const MoveDecision& d) override {
    const std::vector<ObjectTruth> objects = truth.Objects();
    const ObjectTruth* box = FindObject(objects, d.destination);
    const ObjectTruth* held = FindObject(objects, d.object);
    if (!box || !held) return std::nullopt;
    const Box3 b = WorldBox(*box);
    const Footprint f = HorizontalFootprint(*held);
    // Others already inside: their xy.
    std::vector<Eigen::Vector2d> occupants;
    for (const ObjectTruth& o : objects) {
      if (!o.present || o.name == d.object || o.name == d.destination || o.mass_kg <= 0) continue;
      const Box3 ob = WorldBox(o);
      const Eigen::Vector3d c = ob.centre();
      if (c.x() > b.min.x() && c.x() < b.max.x() && c.y() > b.min.y() && c.y() < b.max.y() && ob.min.z() < b.max.z())
        occupants.push_back(c.head<2>());
    }
    // A long object lies along the box's longer interior side.
    const Eigen::Matrix3d R = box->world_T_object.linear();
    const double box_yaw = std::atan2(R(1, 0), R(0, 0));
    const bool x_longer = box->geometry.box_size_m.x() >= box->geometry.box_size_m.y();
    PlaceTarget p;
    p.destination = d.destination;
    p.over = {d.object, "over", d.destination};
    p.placed = {d.object, "in", d.destination};
    const double radius = f.length_m > 0.06 ? f.width_m / 2 : 0.5 * std::hypot(f.length_m, f.width_m);
    p.point_world.head<2>() = FreeSpotInContainer(*box, std::max(radius, 0.02), occupants);
    p.point_world.z() = b.min.z() + 0.012;  // floor top
    p.clearance_m = 0.015;
    if (f.length_m > 0.06) p.heading_rad = box_yaw + (x_longer ? 0.0 : M_PI / 2);
    return p;
  }

 private:
  std::vector<Triplet> goal_;
};

}  // namespace

Eigen::Vector2d FreeSpotInContainer(const ObjectTruth& box, double radius_m,
                                    const std::vector<Eigen::Vector2d>& occupants, double wall_m) {
  const Eigen::Vector3d size = box.geometry.box_size_m;
  const Eigen::Vector2d half(std::max(0.0, size.x() / 2 - wall_m - radius_m),
                             std::max(0.0, size.y() / 2 - wall_m - radius_m));
  const Eigen::Isometry3d& T = box.world_T_object;
  Eigen::Vector2d best = T.translation().head<2>();
  double best_score = -std::numeric_limits<double>::infinity();
  constexpr int kN = 7;
  for (int i = 0; i < kN; ++i) {
    for (int j = 0; j < kN; ++j) {
      const Eigen::Vector3d local((2.0 * i / (kN - 1) - 1) * half.x(), (2.0 * j / (kN - 1) - 1) * half.y(), 0);
      const Eigen::Vector2d p = (T * local).head<2>();
      double clearance = 1.0;
      for (const Eigen::Vector2d& o : occupants) clearance = std::min(clearance, (p - o).norm());
      // Free space first (capped at 12 cm: then nearer the centre wins).
      const double score = std::min(clearance, 0.12) - 0.1 * local.head<2>().norm();
      if (score > best_score + 1e-12) {
        best_score = score;
        best = p;
      }
    }
  }
  return best;
}

std::unique_ptr<TaskLogic> MakeStackingLogic(const std::vector<Triplet>& goal) {
  return std::make_unique<StackingLogic>(goal);
}
std::unique_ptr<TaskLogic> MakePickPlaceLogic(const std::vector<Triplet>& goal) {
  return std::make_unique<PickPlaceLogic>(goal);
}

std::unique_ptr<TaskLogic> MakeTaskLogic(const std::vector<Triplet>& full_goal, bool scale_trial) {
  // (gripper, not_grasped, x) parts of a goal hold by themselves once the object is let go.
  std::vector<Triplet> goal;
  for (const Triplet& t : full_goal)
    if (t.subject != "gripper") goal.push_back(t);
  if (goal.empty()) throw std::invalid_argument("expert: the scenario has no goal");
  const std::string& r = goal.front().relation;
  for (const Triplet& t : goal)
    if (t.relation != r)
      throw std::invalid_argument("expert: a goal mixing relations ('" + r + "', '" + t.relation + "') is not handled");
  if (r == "on") return MakeStackingLogic(goal);
  if (r == "in") return MakePickPlaceLogic(goal);
  if (r == "level" && goal.size() == 1) return MakeScaleLogic(goal.front(), scale_trial);
  throw std::invalid_argument("expert: no task logic for goals of relation '" + r + "'");
}

}  // namespace tts::controllers::expert
