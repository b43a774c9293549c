#include "scenarios/task.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <stdexcept>

#include "common/config/data_path.h"
#include "common/config/rpy.h"
#include "common/config/yaml_config.h"
#include "robots/bullet/bullet_robot.h"
#include "scenarios/balance.h"
#include "scenarios/geometry.h"
#include "scenarios/open_box.h"
#include "scenarios/placement.h"

namespace tts::scenarios {
namespace {

using relations::Triplet;

constexpr double kTableGap = 0.03;  // between objects on the table: room for a finger
constexpr double kTrayGap = 0.004;  // between frogs in a tray
constexpr int kPlacementRestarts = 50;
constexpr double kHandClearance = 0.03;  // take_from_gripper puts nothing this close (xy) under the hand

Eigen::Matrix3d Rpy(const Eigen::Vector3d& rpy) { return config::RpyRotation(rpy); }

std::string Fixed(double v, int digits = 3) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string JoinAnd(const std::vector<std::string>& items) {
  std::string out;
  for (size_t i = 0; i < items.size(); ++i) {
    if (i > 0) out += i + 1 == items.size() ? " and " : ", ";
    out += items[i];
  }
  return out;
}

std::string Replace(std::string text, const std::string& key, const std::string& value) {
  for (size_t at = text.find(key); at != std::string::npos; at = text.find(key, at + value.size()))
    text.replace(at, key.size(), value);
  return text;
}

// The space the hand and fingers take (each link's collision box, grown by kHandClearance
// sideways and below): an object put back on the table must not reach into it. It may go
// under the raised palm (the Franka Hand is 20 cm wide) but not under the low fingertips.
std::vector<Aabb> HandKeepOut(const world::World& world) {
  const robots::BulletRobot& robot = world.robot();
  const robots::RobotDescription& d = robot.description();
  const world::HandLinks& links = world.config().hand_links;
  std::vector<Aabb> boxes;
  for (const std::string* link : {&links.hand, &links.left_finger, &links.right_finger}) {
    const int l = d.LinkIndex(*link);
    Aabb box;
    for (const robots::Shape& s : d.links[l].collisions)
      box.Extend(ShapeAabb(s.geometry, robot.LinkPose(l) * s.link_T_shape));
    box.min -= Eigen::Vector3d::Constant(kHandClearance);
    box.max.head<2>() += Eigen::Vector2d::Constant(kHandClearance);
    boxes.push_back(box);
  }
  return boxes;
}

}  // namespace

// Draws an episode into a Task (the order of draws is documented in task.h).
class TaskBuilder {
 public:
  explicit TaskBuilder(Task* task) : t_(*task), s_(task->spec_), rng_(&task->rng_) {}

  void Run() {
    ChooseFamilyVariant();
    DrawInstances();
    PlaceAll();
    MakeRelations();
  }

  // One object instance to place.
  struct Instance {
    const ObjectTemplate* tmpl = nullptr;
    std::string name;
    double mass_kg = 0.0;
    TaskObject::Role role = TaskObject::Role::kDistractor;
  };

  // A world::ObjectSpec for an instance at a pose.
  static world::ObjectSpec MakeSpec(const Instance& in, const Eigen::Isometry3d& pose,
                                    const world::PhysicsConfig& physics) {
    world::ObjectSpec o;
    o.name = in.name;
    o.geometry = in.tmpl->geometry;
    o.mass_kg = in.mass_kg;
    o.rgba = in.tmpl->rgba;
    o.pose = pose;
    world::ContactMaterial m = physics.object_default;
    if (in.tmpl->friction >= 0) m.lateral_friction = in.tmpl->friction;
    if (in.tmpl->rolling_friction >= 0) m.rolling_friction = in.tmpl->rolling_friction;
    if (in.tmpl->spinning_friction >= 0) m.spinning_friction = in.tmpl->spinning_friction;
    o.material = m;
    return o;
  }

  // The largest box of a frog over its yaw range: (x, y) extent.
  static Eigen::Vector2d FrogFootprint(const ScenarioSpec& s) {
    const ObjectTemplate& frog = s.Object(s.balance.frogs);
    Eigen::Vector2d extent = Eigen::Vector2d::Zero();
    constexpr int kSamples = 33;
    for (int i = 0; i < kSamples; ++i) {
      const double yaw = frog.yaw_rad.min + (frog.yaw_rad.max - frog.yaw_rad.min) * i / (kSamples - 1);
      const Eigen::Isometry3d turn(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
                                   Rpy(frog.rpy_rad));
      extent = extent.cwiseMax(ShapeAabb(frog.geometry, turn).size().head<2>());
    }
    return extent;
  }
  // The strip of left_pan's floor frogs are dropped on: across the beam, as narrow along it
  // as a frog, so every frog has the arm length as its lever (docs/scenarios.md).
  static Eigen::Vector2d FrogStrip(const ScenarioSpec& s) {
    return {s.balance.tray_inner_m.x(), std::min(s.balance.tray_inner_m.y(), FrogFootprint(s).y() + 0.006)};
  }
  // The strip holds this many frogs, one per slot: equal slots along the tray's x, each wide
  // enough for a frog at any yaw of its range and the gap between frogs.
  static int FrogCapacity(const ScenarioSpec& s) {
    return static_cast<int>(std::floor((s.balance.tray_inner_m.x() + kTrayGap) / (FrogFootprint(s).x() + kTrayGap)));
  }
  // Centre of slot i (0-based) in the strip's frame.
  static Eigen::Vector2d FrogSlot(const ScenarioSpec& s, int i) {
    const double length = s.balance.tray_inner_m.x(), pitch = length / FrogCapacity(s);
    return {-length / 2 + pitch * (i + 0.5), 0.0};
  }
  static double LoadHeight(const ScenarioSpec& s) {
    // Centre of a typical load above the tray floor: half the tallest weight or frog.
    double h = 0;
    for (const std::string& w : s.balance.weights)
      h = std::max(h, ShapeAabb(s.Object(w).geometry, Eigen::Isometry3d(Rpy(s.Object(w).rpy_rad))).size().z() / 2);
    return h;
  }

 private:
  [[noreturn]] void Refuse(const std::string& why) const {
    throw config::ConfigError(s_.source + ": cannot draw an episode for seed " + std::to_string(t_.seed_) + ": " + why);
  }

  void ChooseFamilyVariant() {
    if (s_.family == Family::kSs) {
      const size_t i = std::uniform_int_distribution<size_t>(0, s_.stacking.orders.size() - 1)(*rng_);
      t_.stacking_order_ = s_.stacking.orders[i];
      t_.targets_ = t_.stacking_order_;
    } else if (s_.family == Family::kDpp) {
      const size_t i = std::uniform_int_distribution<size_t>(0, s_.specifications.size() - 1)(*rng_);
      const PickPlaceSpec& pp = s_.specifications[i];
      t_.specification_ = pp.name;
      for (const PlacementSpec& p : pp.place) {
        const size_t k = std::uniform_int_distribution<size_t>(0, p.alternatives.size() - 1)(*rng_);
        placements_.push_back({p.alternatives[k], p.into});
        t_.targets_.push_back(p.alternatives[k]);
      }
      // Substitutes (alternatives of any placement) appear only when drawn.
      for (const PickPlaceSpec& any : s_.specifications)
        for (const PlacementSpec& p : any.place)
          if (p.alternatives.size() > 1)
            for (const std::string& a : p.alternatives)
              if (std::find(t_.targets_.begin(), t_.targets_.end(), a) == t_.targets_.end()) left_out_.insert(a);
    } else {
      t_.targets_ = s_.balance.weights;
    }
  }

  Instance Single(const ObjectTemplate& tmpl, int count, int k, double mass) const {
    Instance in;
    in.tmpl = &tmpl;
    const bool numbered =
        count > 1 || tmpl.count.max > 1 || (s_.family == Family::kDsb && tmpl.name == s_.balance.frogs);
    in.name = numbered ? tmpl.name + "_" + std::to_string(k + 1) : tmpl.name;
    in.mass_kg = mass;
    const bool target = std::find(t_.targets_.begin(), t_.targets_.end(), tmpl.name) != t_.targets_.end();
    const bool frog = s_.family == Family::kDsb && tmpl.name == s_.balance.frogs;
    in.role = frog ? TaskObject::Role::kFrog : target ? TaskObject::Role::kTarget : TaskObject::Role::kDistractor;
    return in;
  }

  void DrawInstances() {
    const bool dsb = s_.family == Family::kDsb;
    auto balance_object = [&](const std::string& name) {
      return dsb && (name == s_.balance.frogs ||
                     std::find(s_.balance.weights.begin(), s_.balance.weights.end(), name) != s_.balance.weights.end());
    };
    // Everything but the balance's frogs and weights: count, then mass, in file order.
    std::vector<std::vector<Instance>> per_template(s_.objects.size());
    for (size_t i = 0; i < s_.objects.size(); ++i) {
      const ObjectTemplate& tmpl = s_.objects[i];
      if (left_out_.count(tmpl.name) || balance_object(tmpl.name)) continue;
      const int count = tmpl.count.Draw(rng_);
      const double mass = tmpl.mass_kg.Draw(rng_);
      for (int k = 0; k < count; ++k) per_template[i].push_back(Single(tmpl, count, k, mass));
    }
    t_.perturbation_state_.assign(s_.perturbations.size(), {});
    if (dsb) DrawBalanceLoads(&per_template);
    for (const auto& list : per_template)
      for (const Instance& in : list) instances_.push_back(in);
  }

  // DSB: frog count and mass, weight masses and the perturbations' frog counts, redrawn
  // together until every frog count the perturbations can reach is balanced by a subset.
  void DrawBalanceLoads(std::vector<std::vector<Instance>>* per_template) {
    const BalanceSpec& b = s_.balance;
    const ObjectTemplate& frog = s_.Object(b.frogs);
    const int capacity = FrogCapacity(s_);
    if (capacity < frog.count.min)
      Refuse("left_pan holds at most " + std::to_string(capacity) + " frogs in a row, fewer than balance.frogs' count");
    const double load_h = LoadHeight(s_);
    for (int attempt = 0; attempt < b.max_redraws; ++attempt) {
      const int n0 = frog.count.Draw(rng_);
      const double mf = frog.mass_kg.Draw(rng_);
      std::vector<double> masses;
      for (const std::string& w : b.weights) masses.push_back(s_.Object(w).mass_kg.Draw(rng_));
      std::vector<int> counts(s_.perturbations.size(), 0);
      for (size_t p = 0; p < s_.perturbations.size(); ++p) counts[p] = s_.perturbations[p].count.Draw(rng_);

      // Every combination of how often each frog perturbation fired, and of how many frogs
      // each firing really moved: an addition may find less room in the tray than it asks
      // for and a removal fewer frogs, so every count in between must be solvable too.
      std::vector<int> reachable{n0};
      bool ok = true;
      for (size_t p = 0; p < s_.perturbations.size() && ok; ++p) {
        const PerturbationSpec& ps = s_.perturbations[p];
        if (ps.effect != EffectType::kAddFrogs && ps.effect != EffectType::kRemoveFrogs) continue;
        const int delta = ps.effect == EffectType::kAddFrogs ? counts[p] : -counts[p];
        std::vector<int> next;
        for (int n : reachable)
          for (int j = 0; j <= ps.repeat * std::abs(delta); ++j) next.push_back(n + (delta > 0 ? j : -j));
        std::sort(next.begin(), next.end());
        next.erase(std::unique(next.begin(), next.end()), next.end());
        reachable = next;
      }
      for (int n : reachable)
        ok = ok && n >= 1 && n <= capacity && BalancingSubset(b, n * mf, masses, load_h).has_value();
      // The task must need weights: the frogs alone tilt the scale well beyond level.
      ok = ok && std::abs(PredictedTilt(b, n0 * mf, 0, load_h)) > 1.5 * b.level_tolerance_rad;
      if (!ok) continue;

      auto info = std::make_unique<BalanceInfo>();
      info->level_tolerance_rad = b.level_tolerance_rad;
      info->frog_mass_kg = mf;
      for (size_t i = 0; i < b.weights.size(); ++i) info->weights.push_back({b.weights[i], masses[i]});
      const std::vector<int> subset = *BalancingSubset(b, n0 * mf, masses, load_h);
      for (int i : subset) info->balancing_subset.push_back(b.weights[i]);
      t_.balance_ = std::move(info);
      for (size_t p = 0; p < counts.size(); ++p) t_.perturbation_state_[p].count = counts[p];
      for (size_t i = 0; i < s_.objects.size(); ++i) {
        const ObjectTemplate& tmpl = s_.objects[i];
        if (tmpl.name == b.frogs) {
          for (int k = 0; k < n0; ++k) (*per_template)[i].push_back(Single(tmpl, n0, k, mf));
          t_.next_frog_number_ = n0 + 1;
        }
        for (size_t w = 0; w < b.weights.size(); ++w)
          if (tmpl.name == b.weights[w]) (*per_template)[i].push_back(Single(tmpl, 1, 0, masses[w]));
      }
      return;
    }
    Refuse("no solvable draw of frogs and weight masses in " + std::to_string(b.max_redraws) +
           " tries (widen the mass ranges, the frog counts or balance.level_tolerance)");
  }

  void PlaceAll() {
    for (int restart = 0; restart < kPlacementRestarts; ++restart) {
      std::vector<TaskObject> objects;
      if (TryPlace(&objects)) {
        t_.objects_ = std::move(objects);
        return;
      }
    }
    Refuse("the objects do not fit their regions (" + failed_region_ + ") in " + std::to_string(kPlacementRestarts) +
           " tries");
  }

  bool TryPlace(std::vector<TaskObject>* objects) {
    Placer table(kTableGap), tray(kTrayGap);
    auto add_fixture = [&](const world::ObjectSpec& spec, bool sweep_to_table) {
      Aabb box = SpecAabb(spec);
      if (sweep_to_table) box.min.z() = 0;  // nothing goes under the beam either
      table.Occupy(box);
      objects->push_back({spec, TaskObject::Role::kFixture, "", spec.name, ""});
    };
    std::optional<BalanceModel> balance;
    if (s_.family == Family::kDsb) {
      balance = MakeBalance(s_.balance);
      add_fixture(balance->stand, false);
      add_fixture(balance->beam, true);
    }
    for (const ContainerSpec& c : s_.containers) {
      add_fixture(MakeOpenBox(c), false);
      objects->back().label = c.label;
    }
    const world::PhysicsConfig& physics = t_.scene_.world.physics;
    // DSB's frogs go into left_pan's slots in a random order.
    std::vector<int> frog_slots;
    if (balance) {
      for (int i = 0; i < FrogCapacity(s_); ++i) frog_slots.push_back(i);
      std::shuffle(frog_slots.begin(), frog_slots.end(), *rng_);
    }
    size_t frogs_placed = 0;
    for (const Instance& in : instances_) {
      std::optional<Eigen::Isometry3d> pose;
      const std::vector<robots::Shape> shapes{{in.tmpl->geometry, Eigen::Isometry3d::Identity(), in.tmpl->rgba}};
      if (in.role == TaskObject::Role::kFrog) {
        if (frogs_placed >= frog_slots.size()) {
          failed_region_ = "left_pan";
          return false;
        }
        PlacementArea area{balance->beam.pose * balance->left_pan.object_T_interior, FrogStrip(s_)};
        const double yaw = in.tmpl->yaw_rad.Draw(rng_);
        pose = tray.PlaceAt(area, shapes, Rpy(in.tmpl->rpy_rad), FrogSlot(s_, frog_slots[frogs_placed++]), yaw, 0.001);
      } else if (in.tmpl->region == "left_pan" || in.tmpl->region == "right_pan") {
        const RelationEntity& pan = in.tmpl->region == "left_pan" ? balance->left_pan : balance->right_pan;
        PlacementArea area{balance->beam.pose * pan.object_T_interior, FrogStrip(s_)};
        pose = tray.Place(area, shapes, Rpy(in.tmpl->rpy_rad), in.tmpl->yaw_rad.min, in.tmpl->yaw_rad.max, rng_, 0.001);
      } else {
        const RegionSpec* r = s_.Region(in.tmpl->region);
        PlacementArea area;
        area.world_T_area.translation() << r->centre_m.x(), r->centre_m.y(), 0.0;
        area.size_m = r->size_m;
        pose =
            table.Place(area, shapes, Rpy(in.tmpl->rpy_rad), in.tmpl->yaw_rad.min, in.tmpl->yaw_rad.max, rng_, 0.0005);
      }
      if (!pose) {
        failed_region_ = in.tmpl->region;
        return false;
      }
      objects->push_back({MakeSpec(in, *pose, physics), in.role, in.tmpl->region, in.tmpl->label, in.tmpl->name});
    }
    if (balance) {
      t_.balance_->pivot_world = balance->pivot_world;
      t_.balance_->axis_world = balance->axis_world;
      balance_model_ = *balance;
    }
    return true;
  }

  void MakeRelations() {
    RelationScene& rs = t_.relation_scene_;
    for (const TaskObject& o : t_.objects_) {
      RelationEntity e;
      e.name = o.spec.name;
      for (const ContainerSpec& c : s_.containers)
        if (c.name == e.name) e = OpenBoxEntity(c);
      rs.entities.push_back(e);
    }
    if (balance_model_) {
      rs.entities.push_back(balance_model_->left_pan);
      rs.entities.push_back(balance_model_->right_pan);
      ScaleBinding sb;
      sb.level_tolerance_rad = s_.balance.level_tolerance_rad;
      rs.scale = sb;
    }
    std::vector<Triplet>& goal = t_.goal_;
    auto& pairs = t_.pairs_;
    auto label_of = [&](const std::string& name) {
      for (const TaskObject& o : t_.objects_)
        if (o.spec.name == name) return o.label;
      return name;
    };
    std::string text = s_.instruction;
    if (s_.family == Family::kDsb) {
      goal.push_back({"left_pan", rel::kLevel, "right_pan"});
      pairs.push_back({"left_pan", "right_pan"});
      for (const std::string& w : t_.targets_) pairs.push_back({w, "right_pan"});
    } else if (s_.family == Family::kSs) {
      const std::vector<std::string>& order = t_.stacking_order_;
      for (size_t i = 1; i < order.size(); ++i) goal.push_back({order[i], rel::kOn, order[i - 1]});
      for (const std::string& x : order)
        for (const std::string& y : order)
          if (x != y) pairs.push_back({x, y});
      std::vector<std::string> labels;
      for (const std::string& b : order) labels.push_back(label_of(b));
      std::string joined;
      for (size_t i = 0; i < labels.size(); ++i) joined += (i ? ", " : "") + labels[i];
      text = Replace(text, "{order}", joined);
    } else {
      std::vector<std::string> phrases;
      for (const auto& [object, into] : placements_) {
        goal.push_back({object, rel::kIn, into});
        for (const ContainerSpec& c : s_.containers) pairs.push_back({object, c.name});
        phrases.push_back("the " + label_of(object) + " into the " + label_of(into));
      }
      text = Replace(text, "{placements}", JoinAnd(phrases));
    }
    for (const std::string& x : t_.targets_) goal.push_back({kGripper, rel::kNotGrasped, x});
    for (const std::string& x : t_.targets_) pairs.push_back({kGripper, x});
    t_.instruction_ = text;
  }

  Task& t_;
  const ScenarioSpec& s_;
  std::mt19937_64* rng_;
  std::vector<std::pair<std::string, std::string>> placements_;  // dpp: object, into
  std::set<std::string> left_out_;
  std::vector<Instance> instances_;
  std::optional<BalanceModel> balance_model_;
  std::string failed_region_;
};

Task::Task(const ScenarioSpec& spec, uint64_t seed) : spec_(spec), seed_(seed), rng_(seed) {
  scene_ = world::LoadSceneConfig(config::ResolveDataPath(spec_.scene));
  scene_.objects.clear();
  scene_.cameras = spec_.cameras;
  TaskBuilder(this).Run();
  runtime_rng_.seed(rng_());
}

Task::~Task() = default;

void Task::Build(world::World* world) {
  if (built_) throw std::logic_error("Task::Build: the task is built already (one world per Task)");
  if (world->num_objects() != 0)
    throw std::invalid_argument("Task::Build: the world has objects already; it needs a fresh one");
  for (size_t i = 0; i < objects_.size(); ++i) {
    const int index = world->AddObject(objects_[i].spec);
    relation_scene_.entities[i].object = index;
  }
  for (RelationEntity& e : relation_scene_.entities)
    if (e.name == "left_pan" || e.name == "right_pan") e.object = world->ObjectIndex("scale_beam");
  if (balance_) {
    const int beam = world->ObjectIndex(balance_->beam);
    world->AddHinge(beam, balance_->pivot_world, balance_->axis_world);
    relation_scene_.scale->beam_object = beam;
  }
  built_ = true;
  world_ = world;
}

std::vector<relations::Triplet> Task::TrueRelations(const SceneState& state) const {
  std::vector<relations::Triplet> out;
  out.reserve(pairs_.size());
  for (const auto& [x, y] : pairs_) out.push_back({x, CurrentRelation(state, relation_scene_, x, y), y});
  return out;
}

bool Task::GoalHolds(const SceneState& state) const {
  for (const relations::Triplet& c : goal_)
    if (!Holds(state, relation_scene_, c)) return false;
  // "Balance the scale by placing weights in the right tray": a level scale with no weight in
  // the right pan is not the task done (an arm pressing the pan level is not a balance).
  if (balance_) {
    for (const auto& [name, mass] : balance_->weights)
      if (Holds(state, relation_scene_, {name, rel::kIn, rel::kRightPan})) return true;
    return false;
  }
  return true;
}

Task::Trigger Task::EvaluateTrigger(const PerturbationSpec& p, const SceneState& state, double t_s) const {
  Trigger t;
  switch (p.trigger) {
    case TriggerType::kTime:
      t.on = t_s >= p.time_s;
      t.text = "time " + Fixed(p.time_s, 1) + " s";
      break;
    case TriggerType::kTargetGrasped:
      for (const std::string& name : targets_) {
        const int o = relation_scene_.Get(name).object;
        if (ObjectLifted(state, relation_scene_, o)) {
          t.on = true;
          t.object = o;
          t.text = "target_grasped (" + name + ")";
          break;
        }
      }
      break;
    case TriggerType::kWeightPlaced: {
      int placed = 0;
      for (const std::string& w : targets_) placed += Holds(state, relation_scene_, {w, rel::kIn, "right_pan"});
      t.on = placed >= p.k;
      t.text = "weight_placed k=" + std::to_string(p.k) + " (" + std::to_string(placed) + " in right_pan)";
      break;
    }
    case TriggerType::kGoalHolds:
      t.on = GoalHolds(state);
      t.text = "goal_holds";
      break;
    case TriggerType::kPlaced: {
      int placed = 0;
      for (const relations::Triplet& c : goal_)
        if (c.relation == rel::kOn || c.relation == rel::kIn) placed += Holds(state, relation_scene_, c);
      t.on = placed >= p.k;
      t.text = "placed k=" + std::to_string(p.k) + " (" + std::to_string(placed) + " goal relations hold)";
      break;
    }
  }
  return t;
}

int Task::FrogsPresent(const world::World& world) const {
  int n = 0;
  for (int o = 0; o < world.num_objects(); ++o)
    n += !world.ObjectRemoved(o) && objects_[o].role == TaskObject::Role::kFrog;
  return n;
}

void Task::AddFrogs(world::World* world, int count, PerturbationEvent* e) {
  const ObjectTemplate& frog = spec_.Object(spec_.balance.frogs);
  const SceneState state = world->SceneSnapshot();
  const PlacementArea area{InteriorPose(state, relation_scene_.Get("left_pan")), TaskBuilder::FrogStrip(spec_)};
  Placer tray(kTrayGap);
  for (int o = 0; o < state.num_objects(); ++o)
    if (!state.object(o).removed && objects_[o].role != TaskObject::Role::kFixture)
      tray.Occupy(ObjectAabb(state.object(o)));
  // Free slots in a random order; a slot is free when a frog there clears everything in the pan.
  std::vector<int> slots;
  for (int i = 0; i < TaskBuilder::FrogCapacity(spec_); ++i) slots.push_back(i);
  std::shuffle(slots.begin(), slots.end(), runtime_rng_);
  TaskBuilder::Instance in;
  in.tmpl = &frog;
  in.mass_kg = balance_->frog_mass_kg;
  in.role = TaskObject::Role::kFrog;
  const std::vector<robots::Shape> shapes{{frog.geometry, Eigen::Isometry3d::Identity(), frog.rgba}};
  for (size_t k = 0; k < slots.size() && static_cast<int>(e->added.size()) < count; ++k) {
    const double yaw = frog.yaw_rad.Draw(&runtime_rng_);
    const std::optional<Eigen::Isometry3d> pose =
        tray.PlaceAt(area, shapes, Rpy(frog.rpy_rad), TaskBuilder::FrogSlot(spec_, slots[k]), yaw, 0.003);
    if (!pose) continue;
    in.name = frog.name + "_" + std::to_string(next_frog_number_++);
    objects_.push_back(
        {TaskBuilder::MakeSpec(in, *pose, scene_.world.physics), in.role, "left_pan", frog.label, frog.name});
    RelationEntity entity;
    entity.name = in.name;
    entity.object = world->AddObject(objects_.back().spec);
    relation_scene_.entities.push_back(entity);
    e->added.push_back(in.name);
  }
  e->complete = static_cast<int>(e->added.size()) == count;
}

void Task::RemoveFrogs(world::World* world, int count, PerturbationEvent* e) {
  std::vector<int> present;
  for (int o = 0; o < world->num_objects(); ++o)
    if (!world->ObjectRemoved(o) && objects_[o].role == TaskObject::Role::kFrog) present.push_back(o);
  // The last added first; at least one frog stays (the scale must stay a task).
  for (int k = 0; k < count && present.size() > 1; ++k) {
    const int o = present.back();
    present.pop_back();
    world->RemoveObject(o);
    e->removed.push_back(objects_[o].spec.name);
  }
  e->complete = static_cast<int>(e->removed.size()) == count;
}

void Task::TakeFromGripper(world::World* world, const PerturbationSpec& p, int grasped, PerturbationEvent* e) {
  const SceneState state = world->SceneSnapshot();
  int target = grasped;
  for (size_t k = 0; k < targets_.size() && target < 0; ++k) {
    const int o = world->ObjectIndex(targets_[k]);
    if (ObjectGrasped(state, o, relation_scene_.tolerances)) target = o;
  }
  if (target < 0) {
    e->description = "nothing of the task's was in the gripper; nothing taken";
    return;
  }
  const TaskObject& obj = objects_[target];
  const ObjectTemplate& tmpl = spec_.Object(obj.kind);
  Placer table(kTableGap);
  for (int o = 0; o < state.num_objects(); ++o) {
    if (o == target || state.object(o).removed) continue;
    Aabb box = ObjectAabb(state.object(o));
    if (objects_[o].spec.name == "scale_beam") box.min.z() = 0;
    table.Occupy(box);
  }
  for (const Aabb& box : HandKeepOut(*world)) table.Occupy(box);
  // The perturbation's region (else the object's own) with the object's yaw range, then at any
  // yaw, then every other region of the scenario the same way: a crowded region must not leave
  // the perturbation undone.
  std::vector<const RegionSpec*> regions;
  const std::string first = p.region.empty() ? obj.region : p.region;
  if (const RegionSpec* r = spec_.Region(first)) regions.push_back(r);
  for (const RegionSpec& r : spec_.regions)
    if (r.name != first) regions.push_back(&r);
  std::optional<Eigen::Isometry3d> pose;
  const RegionSpec* where = nullptr;
  for (const RegionSpec* region : regions) {
    PlacementArea area;
    area.world_T_area.translation() << region->centre_m.x(), region->centre_m.y(), 0.0;
    area.size_m = region->size_m;
    for (const Range& yaw : {tmpl.yaw_rad, Range{-M_PI, M_PI}}) {
      pose = table.Place(area, SpecShapes(obj.spec), Rpy(tmpl.rpy_rad), yaw.min, yaw.max, &runtime_rng_, 0.0005, 2000);
      if (pose) break;
    }
    if (pose) {
      where = region;
      break;
    }
  }
  if (!pose) {
    e->description = "no free spot in any region for " + obj.spec.name + "; left in the gripper";
    return;
  }
  world->SetObjectPose(target, *pose);
  e->moved.push_back(obj.spec.name);
  e->complete = true;
  e->description = "took " + obj.spec.name + " out of the gripper and put it on the table at (" +
                   Fixed(pose->translation().x()) + ", " + Fixed(pose->translation().y()) + ") in region '" +
                   where->name + "'";
}

std::vector<PerturbationEvent> Task::Perturb(world::World* world, double t_s) {
  if (!built_ || world != world_) throw std::logic_error("Task::Perturb: call Build with this world first");
  std::vector<PerturbationEvent> events;
  for (size_t i = 0; i < spec_.perturbations.size(); ++i) {
    const PerturbationSpec& p = spec_.perturbations[i];
    PerturbationState& state = perturbation_state_[i];
    // Fires on a rising edge of its trigger, at most `repeat` times. A state trigger (grasped,
    // placed, goal holds) that is already on at the first check was not brought about by the
    // controller — dsb's scale reads level for a moment before the frogs tip it — so the first
    // check only records it; a time trigger fires at its time. Each trigger sees the scene as
    // the perturbations before it left it.
    const Trigger trigger = EvaluateTrigger(p, world->SceneSnapshot(), t_s);
    const bool first_check = !state.checked;
    state.checked = true;
    const bool rising = trigger.on && !state.was_triggered && !(first_check && p.trigger != TriggerType::kTime);
    state.was_triggered = trigger.on;
    if (!rising || state.fired >= p.repeat) continue;
    ++state.fired;
    const PerturbationEvent e = ApplyEffect(world, p, state.count, trigger, t_s);
    state.complete_firings += e.complete;
    state.what.push_back(e.description);
    events.push_back(e);
  }
  return events;
}

PerturbationEvent Task::ApplyEffect(world::World* world, const PerturbationSpec& p, int count, const Trigger& trigger,
                                    double t_s) {
  PerturbationEvent e;
  e.t_s = t_s;
  e.name = p.name;
  e.trigger = trigger.text;
  switch (p.effect) {
    case EffectType::kAddFrogs:
      e.effect = "add_frogs";
      AddFrogs(world, count, &e);
      break;
    case EffectType::kRemoveFrogs:
      e.effect = "remove_frogs";
      RemoveFrogs(world, count, &e);
      break;
    case EffectType::kTakeFromGripper:
      e.effect = "take_from_gripper";
      TakeFromGripper(world, p, trigger.object, &e);
      break;
  }
  if (p.effect == EffectType::kAddFrogs || p.effect == EffectType::kRemoveFrogs) {
    const int now = FrogsPresent(*world);
    const bool add = p.effect == EffectType::kAddFrogs;
    const size_t n = add ? e.added.size() : e.removed.size();
    e.description = std::string(add ? "added " : "removed ") + std::to_string(n) + (n == 1 ? " frog" : " frogs") +
                    (add ? " to" : " from") + " left_pan (now " + std::to_string(now) + " frogs, " +
                    Fixed(now * balance_->frog_mass_kg) + " kg)";
    if (!e.complete) e.description += add ? "; the tray had room for no more" : "; no more frogs to take";
  }
  return e;
}

std::vector<PerturbationOutcome> Task::PerturbationOutcomes() const {
  std::vector<PerturbationOutcome> out;
  for (size_t i = 0; i < spec_.perturbations.size(); ++i) {
    const PerturbationSpec& p = spec_.perturbations[i];
    const PerturbationState& state = perturbation_state_[i];
    PerturbationOutcome o;
    o.name = p.name;
    o.expected_firings = p.repeat;
    o.firings = state.fired;
    o.complete_firings = state.complete_firings;
    o.realized = state.fired == 0                                                ? Realized::kNone
                 : state.fired == p.repeat && state.complete_firings == p.repeat ? Realized::kFull
                                                                                 : Realized::kPartial;
    o.what = state.what;
    out.push_back(o);
  }
  return out;
}

std::string ToString(Realized r) {
  switch (r) {
    case Realized::kFull:
      return "full";
    case Realized::kPartial:
      return "partial";
    case Realized::kNone:
      return "none";
  }
  return "none";
}

}  // namespace tts::scenarios
