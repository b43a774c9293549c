// Scale balancing: (left_pan, level, right_pan). The frogs are what lies in the left pan when
// the episode starts and whatever appears later (a perturbation adds frogs there); the weights
// are the other small movable objects. Their masses are privileged ground truth; the arms are
// equal, so the scale levels when the masses match. The expert aims at the subset of weights
// whose total is closest to the frogs', moving as few weights as it can; when that subset is
// in the pan and the scale has settled but is not level (frogs off-centre, an unmodelled
// tilt), the observed side bounds the total from then on (left lower: more weight is needed).
// A change of the frogs' mass (perturbation) clears those bounds and re-plans, which may take
// weights back out to the table. With `trial` (a demonstrator not going by the masses; `tts
// collect --scale-trial`) every weight goes in first, and the unneeded ones out again once the
// scale has settled.

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

#include "controllers/expert/scene_geometry.h"
#include "controllers/expert/task_logic.h"

namespace tts::controllers::expert {
namespace {

bool InPan(const Box3& object, const ObjectTruth& pan) {
  const Box3 p = WorldBox(pan);
  const Eigen::Vector3d c = object.centre();
  return c.x() > p.min.x() - 0.01 && c.x() < p.max.x() + 0.01 && c.y() > p.min.y() - 0.01 && c.y() < p.max.y() + 0.01 &&
         c.z() > p.min.z() - 0.03 && c.z() < p.max.z() + 0.06;
}

// The trial keeps this far from the frogs' mass with every subset it puts in on the way, and
// ends this much over it (the beam's level band is ~25 g wide each way).
constexpr double kTrialExcessKg = 0.03;

class ScaleLogic final : public TaskLogic {
 public:
  ScaleLogic(Triplet goal, bool trial) : goal_(std::move(goal)), trial_(trial) {}

  std::optional<MoveDecision> Next(const GroundTruth& truth, double t_s) override {
    const std::vector<ObjectTruth> objects = truth.Objects();
    const ObjectTruth* left = FindObject(objects, goal_.subject);
    const ObjectTruth* right = FindObject(objects, goal_.object);
    if (!left || !right) return std::nullopt;

    // Classify once; objects appearing later are frogs (the perturbation drops them in).
    for (const ObjectTruth& o : objects) {
      if (known_.count(o.name) || o.mass_kg <= 0 || o.name == goal_.subject || o.name == goal_.object) continue;
      const Box3 b = WorldBox(o);
      if (b.size().maxCoeff() > 0.1) continue;  // the beam, the stand
      known_.insert(o.name);
      if (initialised_ || InPan(b, *left))
        frogs_.insert(o.name);
      else
        weights_[o.name] = o.world_T_object.translation();
    }
    initialised_ = true;

    // The frogs' moment about the pivot, as the mass that would make it at the right pan's
    // lever arm (frogs lie off the pan's centre; weights go on the centre line).
    const Eigen::Vector2d lc = left->world_T_object.translation().head<2>();
    const Eigen::Vector2d rc = right->world_T_object.translation().head<2>();
    const Eigen::Vector2d mid = (lc + rc) / 2, along = (lc - rc).normalized();
    const double arm = (mid - rc).norm();
    double frog_kg = 0;
    for (const ObjectTruth& o : objects)
      if (o.present && frogs_.count(o.name) && InPan(WorldBox(o), *left))
        frog_kg += o.mass_kg * (o.world_T_object.translation().head<2>() - mid).dot(along) / arm;
    std::vector<std::string> names;
    std::vector<double> masses;
    std::set<std::string> in_right;
    for (const ObjectTruth& o : objects) {
      if (!o.present || !weights_.count(o.name)) continue;
      names.push_back(o.name);
      masses.push_back(o.mass_kg);
      if (InPan(WorldBox(o), *right)) in_right.insert(o.name);
    }
    double in_kg = 0;
    for (std::size_t i = 0; i < names.size(); ++i)
      if (in_right.count(names[i])) in_kg += masses[i];

    // A new load on either side restarts the settling clock; new frogs clear the bounds.
    if (std::abs(frog_kg - frog_kg_) > 0.003) {  // a frog came or went (not one settling)
      if (frog_kg_ >= 0) events_.push_back("replan: frogs now " + std::to_string(frog_kg).substr(0, 5) + " kg");
      frog_kg_ = frog_kg;
      low_kg_ = -1;
      high_kg_ = std::numeric_limits<double>::infinity();
      changed_at_ = t_s;
    }
    if (in_right != last_in_right_) {
      last_in_right_ = in_right;
      changed_at_ = t_s;
    }

    // The scale's response to what is in the pan now, once it has settled.
    std::string relation;
    for (const Triplet& t : truth.Relations())
      if (t.subject == goal_.subject && t.object == goal_.object) relation = t.relation;
    std::set<std::string> desired = Desired(names, masses, in_right);
    if (trial_) {
      // Not going by the masses: every weight goes in, the scale is watched once all are in, and
      // then the weights come out as the usual logic says.
      if (!trial_started_) {
        trial_started_ = true;
        trial_order_ = TrialOrder(names, masses);
        if (!in_right.empty() || trial_order_.empty()) {
          trial_ = false;  // the pan not empty, or no order tips the scale clearly: as usual
        } else {
          events_.push_back("trial: every weight in first (masses unknown)");
        }
      }
      if (trial_) {
        for (const std::string& n : trial_order_)
          if (!in_right.count(n)) return MoveDecision{n, goal_.object, "add " + n + " to " + goal_.object + " (trial)"};
        desired = std::set<std::string>(names.begin(), names.end());
        if (desired == in_right) {
          if (t_s - changed_at_ < settle_s_) return std::nullopt;  // watch the scale tip
          events_.push_back("trial: the left pan " + relation + " with every weight in");
          trial_ = false;
          desired = Desired(names, masses, in_right);
        }
      }
    }
    if (!trial_ && relation == goal_.relation) return std::nullopt;  // level: hold still
    if (desired == in_right) {
      if (t_s - changed_at_ < settle_s_) return std::nullopt;  // let it swing out
      // Settled, the planned set in the pan, and not level: what we saw bounds the total.
      if (relation == "lower") low_kg_ = std::max(low_kg_, in_kg + 1e-6);  // left heavier
      if (relation == "higher") high_kg_ = std::min(high_kg_, in_kg - 1e-6);
      events_.push_back("replan: scale " + relation + " with " + std::to_string(in_kg).substr(0, 5) + " kg in " +
                        goal_.object);
      changed_at_ = t_s;
      return std::nullopt;
    }
    // Take out what is not wanted first, then add (heaviest first).
    for (const std::string& n : in_right)
      if (!desired.count(n)) return MoveDecision{n, "", "take " + n + " out of " + goal_.object};
    std::string best;
    double best_kg = -1;
    for (std::size_t i = 0; i < names.size(); ++i)
      if (desired.count(names[i]) && !in_right.count(names[i]) && masses[i] > best_kg) {
        best = names[i];
        best_kg = masses[i];
      }
    if (best.empty()) return std::nullopt;
    return MoveDecision{best, goal_.object, "add " + best + " to " + goal_.object};
  }

  std::optional<PlaceTarget> Place(const GroundTruth& truth, const MoveDecision& d) override {
    const std::vector<ObjectTruth> objects = truth.Objects();
    const ObjectTruth* held = FindObject(objects, d.object);
    if (!held) return std::nullopt;
    PlaceTarget p;
    p.destination = d.destination;
    if (d.destination.empty()) {
      // Back to the table: near where it started, clear of everything else.
      p.over = {d.object, "apart", goal_.object};
      p.placed = {d.object, "apart", goal_.object};
      p.point_world = FreeTableSpot(objects, d.object, weights_.at(d.object));
      p.clearance_m = 0.01;
      return p;
    }
    const ObjectTruth* pan = FindObject(objects, d.destination);
    if (!pan) return std::nullopt;
    p.over = {d.object, "over", d.destination};
    p.placed = {d.object, "in", d.destination};
    // Along the pan's x (across the beam) only: the lever arm stays that of the pan's centre.
    const Box3 pb = WorldBox(*pan);
    const Eigen::Matrix3d R = pan->world_T_object.linear();
    const Footprint f = HorizontalFootprint(*held);
    const double half = std::max(0.0, pan->geometry.box_size_m.x() / 2 - f.length_m / 2 - 0.008);
    std::vector<Eigen::Vector2d> occupants;
    for (const ObjectTruth& o : objects)
      if (o.present && o.name != d.object && weights_.count(o.name) && InPan(WorldBox(o), *pan))
        occupants.push_back(o.world_T_object.translation().head<2>());
    double best_score = -1e9;
    for (int i = 0; i <= 8; ++i) {
      const double x = (i / 4.0 - 1.0) * half;
      const Eigen::Vector2d q = (pan->world_T_object * Eigen::Vector3d(x, 0, 0)).head<2>();
      double clearance = 1.0;
      for (const Eigen::Vector2d& o : occupants) clearance = std::min(clearance, (q - o).norm());
      const double score = std::min(clearance, 0.1) - 0.1 * std::abs(x);
      if (score > best_score) {
        best_score = score;
        p.point_world.head<2>() = q;
      }
    }
    p.point_world.z() = pb.min.z();
    p.clearance_m = 0.012;
    // Fingers closing along the beam, inside the tray's narrow width (across it, they would
    // meet the neighbours), opened just enough to let go.
    p.tcp_yaw_rad = std::atan2(-R(0, 1), R(1, 1));
    p.release_opening_m = f.width_m + 0.016;
    return p;
  }

 private:
  std::set<std::string> Desired(const std::vector<std::string>& names, const std::vector<double>& masses,
                                const std::set<std::string>& in_right) const {
    const int n = static_cast<int>(names.size());
    std::set<std::string> best;
    double best_cost = std::numeric_limits<double>::infinity();
    for (int mask = 0; mask < (1 << std::min(n, 16)); ++mask) {
      double kg = 0;
      int moves = 0;
      std::set<std::string> s;
      for (int i = 0; i < n; ++i) {
        const bool in = mask & (1 << i);
        if (in) {
          kg += masses[i];
          s.insert(names[i]);
        }
        moves += in != (in_right.count(names[i]) > 0);
      }
      if (kg < low_kg_ || kg > high_kg_) continue;
      // Mass error first (grams matter), then fewer moves.
      const double cost = std::abs(kg - frog_kg_) + 1e-4 * moves;
      if (cost < best_cost) {
        best_cost = cost;
        best = s;
      }
    }
    return best_cost < std::numeric_limits<double>::infinity() ? best : in_right;
  }

  // An order to put every weight in such that no earlier subset levels the scale (each stays
  // kTrialExcessKg from the frogs' mass) and all of them outweigh the frogs by that much; the
  // first such in name order, empty if there is none.
  std::vector<std::string> TrialOrder(const std::vector<std::string>& names, const std::vector<double>& masses) const {
    std::vector<int> order(names.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
    double all_kg = 0;
    for (double m : masses) all_kg += m;
    if (order.size() < 2 || all_kg < frog_kg_ + kTrialExcessKg) return {};
    std::sort(order.begin(), order.end(), [&](int a, int b) { return names[a] < names[b]; });
    do {
      double kg = 0;
      bool clear = true;
      for (std::size_t k = 0; k + 1 < order.size(); ++k) {
        kg += masses[order[k]];
        clear = clear && std::abs(kg - frog_kg_) > kTrialExcessKg;
      }
      if (clear) {
        std::vector<std::string> out;
        for (int i : order) out.push_back(names[i]);
        return out;
      }
    } while (std::next_permutation(order.begin(), order.end(), [&](int a, int b) { return names[a] < names[b]; }));
    return {};
  }

  static Eigen::Vector3d FreeTableSpot(const std::vector<ObjectTruth>& objects, const std::string& self,
                                       const Eigen::Vector3d& home) {
    for (int ring = 0; ring < 6; ++ring) {
      for (int k = 0; k < std::max(1, 8 * ring); ++k) {
        const double a = 2 * M_PI * k / std::max(1, 8 * ring);
        const Eigen::Vector2d p = home.head<2>() + 0.05 * ring * Eigen::Vector2d(std::cos(a), std::sin(a));
        bool free = true;
        for (const ObjectTruth& o : objects) {
          if (!o.present || o.name == self) continue;
          const Box3 b = WorldBox(o);
          if (p.x() > b.min.x() - 0.05 && p.x() < b.max.x() + 0.05 && p.y() > b.min.y() - 0.05 &&
              p.y() < b.max.y() + 0.05)
            free = false;
        }
        if (free) return {p.x(), p.y(), 0.0};
      }
    }
    return {home.x(), home.y(), 0.0};
  }

  Triplet goal_;
  bool trial_ = false;          // the trial still to make or to watch
  bool trial_started_ = false;  // whether it was decided
  std::vector<std::string> trial_order_;
  bool initialised_ = false;
  std::set<std::string> known_, frogs_;
  std::map<std::string, Eigen::Vector3d> weights_;  // name -> where it started
  double frog_kg_ = -1;
  double low_kg_ = -1, high_kg_ = std::numeric_limits<double>::infinity();
  std::set<std::string> last_in_right_;
  double changed_at_ = 0;
  double settle_s_ = 3.0;
};

}  // namespace

std::unique_ptr<TaskLogic> MakeScaleLogic(const Triplet& goal, bool trial) {
  return std::make_unique<ScaleLogic>(goal, trial);
}

}  // namespace tts::controllers::expert
