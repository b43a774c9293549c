#include "scenarios/scenario_spec.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "common/config/data_path.h"
#include "common/config/text_file.h"
#include "common/config/yaml_config.h"
#include "harness/world/scene_config.h"
#include "robots/cameras/camera_rig_yaml.h"
#include "scenarios/scenario_limits.h"

namespace tts::scenarios {
namespace {

using config::ConfigError;
using config::ConfigNode;

// Names the scenario itself gives to things; objects may not take them.
const std::set<std::string> kReserved = {"gripper", "table", "left_pan", "right_pan", "scale_beam", "scale_stand"};

std::string Text(double v) {
  std::ostringstream text;
  text << v;
  return text.str();
}

double Positive(const ConfigNode& node, const std::string& what = "a positive number") {
  const double v = node.AsDouble();
  if (!(v > 0) || !std::isfinite(v)) node.Fail(what);
  return v;
}

double NonNegative(const ConfigNode& node, const std::string& what) {
  const double v = node.AsDouble();
  if (!(v >= 0) || !std::isfinite(v)) node.Fail(what);
  return v;
}

// A number or [min, max] with lo <= min <= max.
Range ReadRange(const ConfigNode& node, double lo, const std::string& what) {
  Range r;
  if (node.IsSequence()) {
    const std::vector<double> v = node.AsDoubles(2);
    r = {v[0], v[1]};
  } else {
    r.min = r.max = node.AsDouble();
  }
  if (!(r.min >= lo) || !(r.max >= r.min) || !std::isfinite(r.max))
    node.Fail(what + " (a number, or [min, max] with min <= max)");
  return r;
}

// A whole number or [min, max] with lo <= min <= max <= hi.
IntRange ReadIntRange(const ConfigNode& node, int lo, int hi, const std::string& what) {
  IntRange r;
  if (node.IsSequence()) {
    if (node.size() != 2) node.Fail(what + " (a whole number or [min, max])");
    r = {node[0].AsInt(), node[1].AsInt()};
  } else {
    r.min = r.max = node.AsInt();
  }
  if (r.min < lo || r.max < r.min) node.Fail(what + " (a whole number, or [min, max] with min <= max)");
  if (r.max > hi) node.Fail(what + ", at most " + std::to_string(hi) + " (the limit in scenarios/scenario_limits.h)");
  return r;
}

// An x, y position within the workspace limit.
Eigen::Vector2d ReadWorkspacePoint(const ConfigNode& node) {
  const Eigen::Vector2d p = node.AsVector<2>();
  if (p.cwiseAbs().maxCoeff() > kScenarioLimits.max_workspace_m)
    node.Fail("x, y within " + Text(kScenarioLimits.max_workspace_m) + " m of the robot base (m)");
  return p;
}

// An angle in radians, within one turn either way.
double ReadAngle(const ConfigNode& node) {
  const double a = node.AsDouble();
  if (std::abs(a) > 2 * M_PI) node.Fail("an angle in [-2 pi, 2 pi] (rad)");
  return a;
}

Eigen::Vector4d ReadColour(const ConfigNode& node) {
  const Eigen::Vector4d rgba = node.AsVector<4>();
  if (rgba.minCoeff() < 0 || rgba.maxCoeff() > 1) node.Fail("four numbers in [0, 1] (r, g, b, a)");
  return rgba;
}

Eigen::Vector2d ReadPositive2(const ConfigNode& node, const std::string& what) {
  const Eigen::Vector2d v = node.AsVector<2>();
  if (!(v.minCoeff() > 0)) node.Fail(what);
  return v;
}

std::string ReadName(const ConfigNode& node) {
  const std::string name = node.AsString();
  bool ok = !name.empty() && (std::isalpha(static_cast<unsigned char>(name[0])) != 0);
  for (char c : name) ok = ok && (std::isalnum(static_cast<unsigned char>(c)) || c == '_');
  if (!ok) node.Fail("a name of letters, digits and '_' starting with a letter");
  return name;
}

std::string DefaultLabel(const std::string& name) {
  std::string label = name;
  std::replace(label.begin(), label.end(), '_', ' ');
  return label;
}

robots::Geometry ReadShape(const ConfigNode& o) {
  robots::Geometry g;
  const ConfigNode shape_node = o["shape"];
  const std::string shape = shape_node.AsString();
  auto forbid = [&](const std::string& key) {
    if (o.Has(key)) o[key].Fail("no '" + key + "' for a " + shape + " (it has no such dimension)");
  };
  if (shape == "box") {
    g.type = robots::Geometry::Type::kBox;
    g.box_size_m = o["size"].AsVector<3>();
    if (!(g.box_size_m.minCoeff() > 0)) o["size"].Fail("three positive lengths (m)");
    forbid("radius");
    forbid("length");
  } else if (shape == "sphere") {
    g.type = robots::Geometry::Type::kSphere;
    g.radius_m = Positive(o["radius"], "a positive radius (m)");
    forbid("size");
    forbid("length");
  } else if (shape == "cylinder" || shape == "capsule") {
    g.type = shape == "cylinder" ? robots::Geometry::Type::kCylinder : robots::Geometry::Type::kCapsule;
    g.radius_m = Positive(o["radius"], "a positive radius (m)");
    g.length_m = Positive(o["length"], "a positive length (m)");
    forbid("size");
  } else {
    shape_node.Fail("one of box, sphere, cylinder, capsule");
  }
  return g;
}

ObjectTemplate ReadObject(const ConfigNode& o) {
  o.RequireOnlyKeys({"name", "label", "shape", "size", "radius", "length", "mass", "rgba", "friction",
                     "rolling_friction", "spinning_friction", "rpy", "yaw", "region", "count"});
  ObjectTemplate t;
  t.name = ReadName(o["name"]);
  t.label = o.Has("label") ? o["label"].AsString() : DefaultLabel(t.name);
  t.geometry = ReadShape(o);
  if (o.Has("mass")) {
    t.mass_kg = ReadRange(o["mass"], 0.0, "a mass > 0 kg");
    if (!(t.mass_kg.min > 0)) o["mass"].Fail("a mass > 0 kg, or [min, max] of such masses");
  }
  if (o.Has("rgba")) t.rgba = ReadColour(o["rgba"]);
  if (o.Has("friction")) t.friction = NonNegative(o["friction"], "a friction coefficient >= 0");
  if (o.Has("rolling_friction")) t.rolling_friction = NonNegative(o["rolling_friction"], "a friction coefficient >= 0");
  if (o.Has("spinning_friction"))
    t.spinning_friction = NonNegative(o["spinning_friction"], "a friction coefficient >= 0");
  if (o.Has("rpy")) t.rpy_rad = o["rpy"].AsVector<3>();
  if (o.Has("yaw")) t.yaw_rad = ReadRange(o["yaw"], -1e9, "a yaw (rad)");
  if (o.Has("region")) t.region = ReadName(o["region"]);
  if (o.Has("count")) t.count = ReadIntRange(o["count"], 1, kScenarioLimits.max_count, "a count >= 1");
  return t;
}

ContainerSpec ReadContainer(const ConfigNode& c) {
  c.RequireOnlyKeys({"name", "label", "inner_size", "height", "wall", "mass", "rgba", "position", "yaw"});
  ContainerSpec s;
  s.name = ReadName(c["name"]);
  s.label = c.Has("label") ? c["label"].AsString() : DefaultLabel(s.name);
  if (c.Has("inner_size"))
    s.inner_size_m = ReadPositive2(c["inner_size"], "two positive lengths (m): x, y inside the walls");
  if (c.Has("height")) s.height_m = Positive(c["height"], "a positive height (m)");
  if (c.Has("wall")) s.wall_m = Positive(c["wall"], "a positive thickness (m)");
  if (s.wall_m >= s.height_m) c["wall"].Fail("a wall thinner than the box is high");
  if (c.Has("mass")) s.mass_kg = NonNegative(c["mass"], "a mass >= 0 kg (0: static)");
  if (c.Has("rgba")) s.rgba = ReadColour(c["rgba"]);
  s.position_m = ReadWorkspacePoint(c["position"]);
  if (c.Has("yaw")) s.yaw_rad = ReadAngle(c["yaw"]);
  return s;
}

BalanceSpec ReadBalance(const ConfigNode& b) {
  b.RequireOnlyKeys({"position", "pivot_height", "arm_length", "tray_inner", "tray_rim", "beam_mass", "com_below_pivot",
                     "angular_damping", "beam_rgba", "stand_rgba", "level_tolerance", "solvable_margin", "frogs",
                     "weights", "max_redraws"});
  BalanceSpec s;
  if (b.Has("position")) s.position_m = ReadWorkspacePoint(b["position"]);
  if (b.Has("pivot_height")) s.pivot_height_m = Positive(b["pivot_height"], "a positive height (m)");
  if (b.Has("arm_length")) {
    s.arm_length_m = Positive(b["arm_length"], "a positive length (m)");
    if (s.arm_length_m > kScenarioLimits.max_scale_arm_m)
      b["arm_length"].Fail("at most " + Text(kScenarioLimits.max_scale_arm_m) +
                           " m (a scale the arm can reach both pans of)");
  }
  if (b.Has("tray_inner"))
    s.tray_inner_m = ReadPositive2(b["tray_inner"], "two positive lengths (m): across, along the beam");
  if (b.Has("tray_rim")) s.tray_rim_m = Positive(b["tray_rim"], "a positive height (m)");
  if (b.Has("beam_mass")) s.beam_mass_kg = Positive(b["beam_mass"], "a mass > 0 kg");
  if (b.Has("com_below_pivot"))
    s.com_below_pivot_m = Positive(b["com_below_pivot"], "a positive depth (m): the beam must hang below its pivot");
  if (b.Has("angular_damping")) {
    s.angular_damping = b["angular_damping"].AsDouble();
    if (!(s.angular_damping >= 0 && s.angular_damping < 1)) b["angular_damping"].Fail("a damping in [0, 1)");
  }
  if (b.Has("beam_rgba")) s.beam_rgba = ReadColour(b["beam_rgba"]);
  if (b.Has("stand_rgba")) s.stand_rgba = ReadColour(b["stand_rgba"]);
  if (b.Has("level_tolerance")) s.level_tolerance_rad = Positive(b["level_tolerance"], "a positive angle (rad)");
  if (b.Has("solvable_margin")) {
    s.solvable_margin = b["solvable_margin"].AsDouble();
    if (!(s.solvable_margin > 0 && s.solvable_margin <= 1)) b["solvable_margin"].Fail("a fraction in (0, 1]");
  }
  if (b.Has("max_redraws")) {
    s.max_redraws = b["max_redraws"].AsInt();
    if (s.max_redraws < 1 || s.max_redraws > kScenarioLimits.max_redraws)
      b["max_redraws"].Fail("a whole number from 1 to " + std::to_string(kScenarioLimits.max_redraws));
  }
  if (s.arm_length_m <= s.tray_inner_m.y() / 2 + 0.03)
    b["arm_length"].Fail("an arm longer than half a tray plus the stand's yoke (" +
                         std::to_string(s.tray_inner_m.y() / 2 + 0.03) + " m)");
  if (s.pivot_height_m < 0.08) b["pivot_height"].Fail("a pivot at least 0.08 m above the table (room for the stand)");
  s.frogs = ReadName(b["frogs"]);
  const ConfigNode w = b["weights"];
  if (!w.IsSequence() || w.size() == 0) w.Fail("a non-empty list of object names");
  if (w.size() > 12) w.Fail("at most 12 weights (solvability checks every subset)");
  for (size_t i = 0; i < w.size(); ++i) s.weights.push_back(ReadName(w[i]));
  return s;
}

std::vector<std::string> ReadNames(const ConfigNode& node, const std::string& what) {
  std::vector<std::string> names;
  if (node.IsSequence()) {
    for (size_t i = 0; i < node.size(); ++i) names.push_back(ReadName(node[i]));
  } else {
    names.push_back(ReadName(node));
  }
  if (names.empty()) node.Fail(what);
  return names;
}

PerturbationSpec ReadPerturbation(const ConfigNode& p, size_t index) {
  p.RequireOnlyKeys({"name", "trigger", "effect", "repeat"});
  PerturbationSpec s;
  s.name = p.Has("name") ? ReadName(p["name"]) : "perturbation_" + std::to_string(index);
  if (p.Has("repeat")) {
    s.repeat = p["repeat"].AsInt();
    if (s.repeat < 1 || s.repeat > kScenarioLimits.max_repeat)
      p["repeat"].Fail("a whole number from 1 to " + std::to_string(kScenarioLimits.max_repeat));
  }
  const ConfigNode t = p["trigger"];
  if (!t.IsMap()) t.Fail("a map with 'type' (time, target_grasped, weight_placed, placed, goal_holds)");
  const ConfigNode tt = t["type"];
  const std::string type = tt.AsString();
  if (type == "time") {
    t.RequireOnlyKeys({"type", "time_s"});
    s.trigger = TriggerType::kTime;
    s.time_s = NonNegative(t["time_s"], "a time >= 0 s");
    if (s.repeat != 1)
      p["repeat"].Fail("repeat: 1 for a time trigger (it fires once; add another perturbation for a later time)");
  } else if (type == "target_grasped" || type == "goal_holds") {
    t.RequireOnlyKeys({"type"});
    s.trigger = type == "goal_holds" ? TriggerType::kGoalHolds : TriggerType::kTargetGrasped;
  } else if (type == "weight_placed" || type == "placed") {
    t.RequireOnlyKeys({"type", "k"});
    s.trigger = type == "placed" ? TriggerType::kPlaced : TriggerType::kWeightPlaced;
    s.k = t.Get("k", 1);
    if (s.k < 1) t["k"].Fail("a whole number >= 1");
  } else {
    tt.Fail("one of time, target_grasped, weight_placed, placed, goal_holds");
  }
  const ConfigNode e = p["effect"];
  if (!e.IsMap()) e.Fail("a map with 'type' (add_frogs, remove_frogs, take_from_gripper)");
  const ConfigNode et = e["type"];
  const std::string effect = et.AsString();
  if (effect == "add_frogs" || effect == "remove_frogs") {
    e.RequireOnlyKeys({"type", "count"});
    s.effect = effect == "add_frogs" ? EffectType::kAddFrogs : EffectType::kRemoveFrogs;
    s.count = ReadIntRange(e["count"], 1, kScenarioLimits.max_count, "a count >= 1");
  } else if (effect == "take_from_gripper") {
    e.RequireOnlyKeys({"type", "region"});
    s.effect = EffectType::kTakeFromGripper;
    if (e.Has("region")) s.region = ReadName(e["region"]);
  } else {
    et.Fail("one of add_frogs, remove_frogs, take_from_gripper");
  }
  return s;
}

uint64_t ReadSeed(const ConfigNode& node) {
  const std::string text = node.AsString();
  if (text.empty() || text.size() > 19 || !std::all_of(text.begin(), text.end(), ::isdigit))
    node.Fail("a whole number >= 0 (at most 19 digits)");
  return std::stoull(text);
}

// {name} placeholders of an instruction template, each one of `allowed`.
void CheckPlaceholders(const ConfigNode& node, const std::vector<std::string>& allowed) {
  const std::string text = node.AsString();
  std::string list;
  for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + ("{" + a + "}");
  for (size_t open = text.find('{'); open != std::string::npos; open = text.find('{', open + 1)) {
    const size_t close = text.find('}', open);
    const std::string key = close == std::string::npos ? "" : text.substr(open + 1, close - open - 1);
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end())
      node.Fail("a text whose placeholders are among: " + (list.empty() ? std::string("(none)") : list));
  }
}

}  // namespace

std::string ToString(Family family) {
  switch (family) {
    case Family::kDsb:
      return "dsb";
    case Family::kSs:
      return "ss";
    case Family::kDpp:
      return "dpp";
  }
  return "?";
}

std::string ToString(Setting setting) {
  switch (setting) {
    case Setting::kSeen:
      return "seen";
    case Setting::kUnseen:
      return "unseen";
    case Setting::kPerturbed:
      return "perturbed";
    case Setting::kHuman:
      return "human";
  }
  return "?";
}

double Range::Draw(std::mt19937_64* rng) const {
  if (min == max) return min;
  return std::uniform_real_distribution<double>(min, max)(*rng);
}

int IntRange::Draw(std::mt19937_64* rng) const {
  if (min == max) return min;
  return std::uniform_int_distribution<int>(min, max)(*rng);
}

uint64_t ScenarioSpec::EpisodeSeed(int episode) const {
  if (episode < 0) throw std::out_of_range("negative episode index");
  if (static_cast<size_t>(episode) < seeds.size()) return seeds[episode];
  return base_seed + static_cast<uint64_t>(episode);
}

const ObjectTemplate& ScenarioSpec::Object(const std::string& object_name) const {
  for (const ObjectTemplate& o : objects)
    if (o.name == object_name) return o;
  throw std::out_of_range(source + ": no object template named '" + object_name + "'");
}

const RegionSpec* ScenarioSpec::Region(const std::string& region_name) const {
  for (const RegionSpec& r : regions)
    if (r.name == region_name) return &r;
  return nullptr;
}

ScenarioSpec LoadScenario(const std::string& path) {
  const std::string resolved = config::ResolveDataPath(path);
  return ParseScenario(config::ReadTextFile(resolved), resolved);
}

namespace {

Family ReadFamily(const ConfigNode& fam) {
  const std::string family = fam.AsString();
  if (family == "dsb") return Family::kDsb;
  if (family == "ss") return Family::kSs;
  if (family == "dpp") return Family::kDpp;
  fam.Fail("one of dsb, ss, dpp");
  return Family::kDsb;
}

Setting ReadSetting(const ConfigNode& set) {
  const std::string setting = set.AsString();
  if (setting == "seen") return Setting::kSeen;
  if (setting == "unseen") return Setting::kUnseen;
  if (setting == "perturbed") return Setting::kPerturbed;
  if (setting == "human") return Setting::kHuman;
  set.Fail("one of seen, unseen, perturbed, human");
  return Setting::kSeen;
}

// The scene: read now so that a bad scene file is refused before anything runs.
world::SceneConfig ReadScene(const ConfigNode& root, const std::string& source, ScenarioSpec* spec) {
  if (root.Has("scene")) spec->scene = root["scene"].AsString();
  try {
    return world::LoadSceneConfig(config::ResolveDataPath(spec->scene));
  } catch (const ConfigError& e) {
    throw ConfigError(source + ": key 'scene': the scene file is not valid: " + e.what());
  }
}

// time_limit_s, success_hold_s, cameras (the scene's rig at 128×128 unless the scenario's
// `cameras:` says otherwise) and seeds.
void ReadEpisodeKeys(const ConfigNode& root, const world::SceneConfig& scene, ScenarioSpec* spec) {
  spec->time_limit_s = Positive(root["time_limit_s"], "a positive time limit (s)");
  if (spec->time_limit_s > kScenarioLimits.max_time_limit_s)
    root["time_limit_s"].Fail("a time limit of at most " + Text(kScenarioLimits.max_time_limit_s) + " s");
  if (root.Has("success_hold_s")) spec->success_hold_s = NonNegative(root["success_hold_s"], "a time >= 0 s");
  spec->cameras = scene.cameras;
  robots::SetOutputSize(&spec->cameras, 128, 128);
  if (root.Has("cameras")) spec->cameras = robots::ReadCameraRig(root["cameras"], spec->cameras);
  if (root.Has("seeds")) {
    const ConfigNode s = root["seeds"];
    if (s.IsSequence()) {
      if (s.size() == 0) s.Fail("a non-empty list of seeds, or {base: N}");
      for (size_t i = 0; i < s.size(); ++i) spec->seeds.push_back(ReadSeed(s[i]));
    } else if (s.IsMap()) {
      s.RequireOnlyKeys({"base"});
      spec->base_seed = ReadSeed(s["base"]);
    } else {
      s.Fail("a list of seeds, or {base: N} (episode i uses N + i)");
    }
  }
}

// Regions: rectangles on the table, within the arm's reach.
void ReadRegions(const ConfigNode& root, const world::SceneConfig& scene, ScenarioSpec* spec) {
  if (!root.Has("regions")) return;
  const Eigen::Vector2d base_xy = scene.world.world_T_robot_base.translation().head<2>();
  const Eigen::Vector2d table_lo = scene.world.table_centre_m - scene.world.table_size_m / 2;
  const Eigen::Vector2d table_hi = scene.world.table_centre_m + scene.world.table_size_m / 2;
  const ConfigNode regions = root["regions"];
  if (!regions.IsSequence()) regions.Fail("a list of regions {name, centre, size}");
  for (size_t i = 0; i < regions.size(); ++i) {
    const ConfigNode r = regions[i];
    r.RequireOnlyKeys({"name", "centre", "size"});
    RegionSpec region;
    region.name = ReadName(r["name"]);
    if (spec->Region(region.name) || kReserved.count(region.name)) r["name"].Fail("a region name not used before");
    region.centre_m = r["centre"].AsVector<2>();
    region.size_m = ReadPositive2(r["size"], "two positive lengths (m)");
    const Eigen::Vector2d lo = region.centre_m - region.size_m / 2, hi = region.centre_m + region.size_m / 2;
    if ((lo.array() < table_lo.array()).any() || (hi.array() > table_hi.array()).any())
      r["size"].Fail("a region on the table");
    for (const Eigen::Vector2d& corner : {lo, hi, Eigen::Vector2d(lo.x(), hi.y()), Eigen::Vector2d(hi.x(), lo.y())}) {
      const double reach = (corner - base_xy).norm();
      if (reach < 0.25 || reach > 0.8)
        r["size"].Fail("a region within the arm's reach (every corner 0.25-0.8 m from the robot base)");
    }
    spec->regions.push_back(region);
  }
}

// Objects; their names (and their instances' names) go into `names`.
void ReadObjects(const ConfigNode& root, ScenarioSpec* spec, std::set<std::string>* names) {
  const ConfigNode objects = root["objects"];
  if (!objects.IsSequence() || objects.size() == 0) objects.Fail("a non-empty list of objects");
  for (size_t i = 0; i < objects.size(); ++i) {
    const ConfigNode o = objects[i];
    ObjectTemplate t = ReadObject(o);
    if (kReserved.count(t.name) || names->count(t.name))
      o["name"].Fail(
          "a name not used by another object or by the scene (gripper, table, left_pan, right_pan, scale_beam, "
          "scale_stand)");
    names->insert(t.name);
    // Several instances are named name_1, name_2, ...: those names must be free as well, and stay so.
    if (t.count.max > 1)
      for (int k = 1; k <= t.count.max; ++k)
        if (!names->insert(t.name + "_" + std::to_string(k)).second)
          o["count"].Fail("a count whose instance names (" + t.name + "_1 ... " + t.name + "_" +
                          std::to_string(t.count.max) + ") no other object uses");
    const bool dsb_frogs = spec->family == Family::kDsb && root.Has("balance") && root["balance"].Has("frogs") &&
                           root["balance"]["frogs"].AsString() == t.name;
    if (t.region.empty()) {
      if (!dsb_frogs) o["region"].AsString();  // "missing" error
      t.region = "left_pan";
    }
    const bool pan = spec->family == Family::kDsb && (t.region == "left_pan" || t.region == "right_pan");
    if (!pan && !spec->Region(t.region))
      o["region"].Fail("the name of a region under 'regions'" +
                       std::string(spec->family == Family::kDsb ? " (or left_pan, right_pan)" : ""));
    spec->objects.push_back(t);
  }
}

// A family's section may only be in that family's scenarios.
void RequireFamilySections(const ConfigNode& root, Family family) {
  auto only_for = [&](const std::string& key, Family f) {
    if (root.Has(key) && family != f)
      root[key].Fail("no '" + key + "' for family " + ToString(family) + " (it belongs to " + ToString(f) + ")");
  };
  only_for("balance", Family::kDsb);
  only_for("stacking", Family::kSs);
  only_for("containers", Family::kDpp);
  only_for("specifications", Family::kDpp);
}

// `name` (at `node`) names an object of `spec` with count 1.
void RequireSingleObject(const ScenarioSpec& spec, const ConfigNode& node, const std::string& name) {
  const ObjectTemplate* t = nullptr;
  for (const ObjectTemplate& o : spec.objects)
    if (o.name == name) t = &o;
  if (!t) node.Fail("the name of an object under 'objects'");
  if (t->count.max != 1) node.Fail("an object with count 1 ('" + name + "' has several instances)");
}

// dsb's `balance`.
void ReadDsbSection(const ConfigNode& root, ScenarioSpec* spec) {
  const ConfigNode b = root["balance"];
  spec->balance = ReadBalance(b);
  const ObjectTemplate* frogs = nullptr;
  for (const ObjectTemplate& o : spec->objects)
    if (o.name == spec->balance.frogs) frogs = &o;
  if (!frogs) b["frogs"].Fail("the name of an object under 'objects'");
  if (frogs->region != "left_pan") b["frogs"].Fail("frogs whose region is left_pan (or absent)");
  std::set<std::string> seen;
  for (size_t i = 0; i < spec->balance.weights.size(); ++i) {
    const std::string& w = spec->balance.weights[i];
    RequireSingleObject(*spec, b["weights"][i], w);
    if (w == spec->balance.frogs || !seen.insert(w).second) b["weights"][i].Fail("a weight named once, not the frogs");
  }
  for (const ObjectTemplate& o : spec->objects)
    if (o.region == "right_pan") root["objects"].Fail("no object starting in right_pan (the robot fills it)");
}

// ss's `stacking`.
void ReadSsSection(const ConfigNode& root, ScenarioSpec* spec) {
  const ConfigNode s = root["stacking"];
  s.RequireOnlyKeys({"orders"});
  const ConfigNode orders = s["orders"];
  if (!orders.IsSequence() || orders.size() == 0)
    orders.Fail("a non-empty list of stacking orders (each a list of block names, bottom to top)");
  for (size_t i = 0; i < orders.size(); ++i) {
    const ConfigNode order = orders[i];
    if (!order.IsSequence() || order.size() < 2)
      order.Fail("a stacking order of at least two block names, bottom to top");
    std::vector<std::string> blocks;
    for (size_t j = 0; j < order.size(); ++j) {
      const std::string name = ReadName(order[j]);
      RequireSingleObject(*spec, order[j], name);
      if (std::find(blocks.begin(), blocks.end(), name) != blocks.end())
        order[j].Fail("a block not already in this order");
      blocks.push_back(name);
    }
    spec->stacking.orders.push_back(blocks);
  }
}

// dpp's `containers` (their names join `names`) and `specifications`.
void ReadDppSections(const ConfigNode& root, ScenarioSpec* spec, std::set<std::string>* names) {
  const ConfigNode containers = root["containers"];
  if (!containers.IsSequence() || containers.size() == 0) containers.Fail("a non-empty list of containers");
  for (size_t i = 0; i < containers.size(); ++i) {
    ContainerSpec c = ReadContainer(containers[i]);
    if (kReserved.count(c.name) || names->count(c.name))
      containers[i]["name"].Fail("a name not used by another object or container");
    names->insert(c.name);
    spec->containers.push_back(c);
  }
  const ConfigNode specs = root["specifications"];
  if (!specs.IsSequence() || specs.size() == 0) specs.Fail("a non-empty list of specifications {name, place}");
  for (size_t i = 0; i < specs.size(); ++i) {
    const ConfigNode sp = specs[i];
    sp.RequireOnlyKeys({"name", "place"});
    PickPlaceSpec pp;
    pp.name = sp.Has("name") ? sp["name"].AsString() : "specification_" + std::to_string(i);
    const ConfigNode place = sp["place"];
    if (!place.IsSequence() || place.size() == 0) place.Fail("a non-empty list of {object, into}");
    std::set<std::string> used;
    for (size_t j = 0; j < place.size(); ++j) {
      const ConfigNode pl = place[j];
      pl.RequireOnlyKeys({"object", "into"});
      PlacementSpec placement;
      placement.alternatives = ReadNames(pl["object"], "an object name or a list of alternatives");
      for (size_t k = 0; k < placement.alternatives.size(); ++k) {
        const ConfigNode which = pl["object"].IsSequence() ? pl["object"][k] : pl["object"];
        RequireSingleObject(*spec, which, placement.alternatives[k]);
        if (!used.insert(placement.alternatives[k]).second) which.Fail("an object placed only once per specification");
      }
      placement.into = ReadName(pl["into"]);
      if (std::none_of(spec->containers.begin(), spec->containers.end(),
                       [&](const ContainerSpec& c) { return c.name == placement.into; }))
        pl["into"].Fail("the name of a container under 'containers'");
      pp.place.push_back(placement);
    }
    spec->specifications.push_back(pp);
  }
}

// The instruction template and the placeholders its family allows.
void ReadInstruction(const ConfigNode& root, ScenarioSpec* spec) {
  const ConfigNode instruction = root["instruction"];
  spec->instruction = instruction.AsString();
  if (spec->instruction.empty()) instruction.Fail("a non-empty instruction");
  if (spec->family == Family::kDsb) CheckPlaceholders(instruction, {});
  if (spec->family == Family::kSs) CheckPlaceholders(instruction, {"order"});
  if (spec->family == Family::kDpp) CheckPlaceholders(instruction, {"placements"});
}

void ReadPerturbations(const ConfigNode& root, ScenarioSpec* spec) {
  if (!root.Has("perturbations")) return;
  const ConfigNode ps = root["perturbations"];
  if (!ps.IsSequence()) ps.Fail("a list of perturbations {name, trigger, effect}");
  if (ps.size() > static_cast<size_t>(kScenarioLimits.max_perturbations))
    ps.Fail("at most " + std::to_string(kScenarioLimits.max_perturbations) + " perturbations");
  std::set<std::string> pnames;
  for (size_t i = 0; i < ps.size(); ++i) {
    PerturbationSpec p = ReadPerturbation(ps[i], i);
    if (!pnames.insert(p.name).second) ps[i]["name"].Fail("a perturbation name not used before");
    const bool frog_effect = p.effect == EffectType::kAddFrogs || p.effect == EffectType::kRemoveFrogs;
    if (frog_effect && spec->family != Family::kDsb)
      ps[i]["effect"]["type"].Fail("an effect of family " + ToString(spec->family) +
                                   " (add_frogs / remove_frogs are dsb's)");
    if (p.trigger == TriggerType::kWeightPlaced) {
      if (spec->family != Family::kDsb)
        ps[i]["trigger"]["type"].Fail("a trigger of family " + ToString(spec->family) + " (weight_placed is dsb's)");
      if (p.k > static_cast<int>(spec->balance.weights.size()))
        ps[i]["trigger"]["k"].Fail("k at most the number of weights");
    }
    if (!p.region.empty() && !spec->Region(p.region))
      ps[i]["effect"]["region"].Fail("the name of a region under 'regions'");
    spec->perturbations.push_back(p);
  }
}

// The most objects an episode can hold: every count at its maximum, and every frog that
// perturbations can add.
void CheckObjectCount(const ConfigNode& root, const ScenarioSpec& spec) {
  long most = 0;
  for (const ObjectTemplate& t : spec.objects) most += t.count.max;
  for (const PerturbationSpec& p : spec.perturbations)
    if (p.effect == EffectType::kAddFrogs) most += static_cast<long>(p.count.max) * p.repeat;
  if (most > kScenarioLimits.max_objects)
    root["objects"].Fail("objects whose counts (and the frogs perturbations add) come to at most " +
                         std::to_string(kScenarioLimits.max_objects) + " (they come to " + std::to_string(most) + ")");
}

}  // namespace

ScenarioSpec ParseScenario(const std::string& yaml, const std::string& source) {
  const ConfigNode root = ConfigNode::Parse(yaml, source);
  if (!root.IsMap()) root.Fail("a map of scenario keys");
  root.RequireOnlyKeys({"family", "setting", "scene", "time_limit_s", "success_hold_s", "cameras", "seeds",
                        "instruction", "regions", "objects", "containers", "balance", "stacking", "specifications",
                        "perturbations"});
  ScenarioSpec spec;
  spec.source = source;
  spec.yaml = yaml;
  spec.name = std::filesystem::path(source).stem().string();
  spec.family = ReadFamily(root["family"]);
  spec.setting = ReadSetting(root["setting"]);
  const world::SceneConfig scene = ReadScene(root, source, &spec);
  ReadEpisodeKeys(root, scene, &spec);
  ReadRegions(root, scene, &spec);
  std::set<std::string> names;  // of objects, their instances and containers
  ReadObjects(root, &spec, &names);
  RequireFamilySections(root, spec.family);
  switch (spec.family) {
    case Family::kDsb:
      ReadDsbSection(root, &spec);
      break;
    case Family::kSs:
      ReadSsSection(root, &spec);
      break;
    case Family::kDpp:
      ReadDppSections(root, &spec, &names);
      break;
  }
  ReadInstruction(root, &spec);
  ReadPerturbations(root, &spec);
  CheckObjectCount(root, spec);
  return spec;
}

}  // namespace tts::scenarios
