#include "scenarios/scenario_summary.h"

#include <cstdio>
#include <vector>

namespace tts::scenarios {
namespace {

std::string Number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::string RangeText(const Range& r) { return r.min == r.max ? Number(r.min) : Number(r.min) + "–" + Number(r.max); }
std::string RangeText(const IntRange& r) {
  return r.min == r.max ? std::to_string(r.min) : std::to_string(r.min) + "–" + std::to_string(r.max);
}

std::string Plural(const IntRange& n, const std::string& one, const std::string& many) {
  return RangeText(n) + " " + (n.min == 1 && n.max == 1 ? one : many);
}

std::string Join(const std::vector<std::string>& items, const std::string& sep) {
  std::string out;
  for (const std::string& s : items) out += (out.empty() ? "" : sep) + s;
  return out;
}

std::string Label(const ScenarioSpec& spec, const std::string& name) {
  for (const ObjectTemplate& o : spec.objects)
    if (o.name == name) return o.label;
  return name;
}

std::string Trigger(const PerturbationSpec& p) {
  switch (p.trigger) {
    case TriggerType::kTime:
      return "at " + Number(p.time_s) + " s";
    case TriggerType::kTargetGrasped:
      return "when a target is grasped and lifted";
    case TriggerType::kWeightPlaced:
      return "when " + std::to_string(p.k) + (p.k == 1 ? " weight is" : " weights are") + " in right_pan";
    case TriggerType::kGoalHolds:
      return "when the goal first holds";
    case TriggerType::kPlaced:
      return "when " + std::to_string(p.k) + " goal placement" + (p.k == 1 ? " holds" : "s hold");
  }
  return "";
}

std::string Perturbation(const PerturbationSpec& p) {
  std::string effect;
  switch (p.effect) {
    case EffectType::kAddFrogs:
      effect = Plural(p.count, "frog", "frogs") + " added";
      break;
    case EffectType::kRemoveFrogs:
      effect = Plural(p.count, "frog", "frogs") + " removed";
      break;
    case EffectType::kTakeFromGripper:
      effect = "the grasped target taken out of the gripper and put back on the table" +
               (p.region.empty() ? std::string() : " (" + p.region + ")");
      break;
  }
  return p.name + ": " + effect + " " + Trigger(p) +
         (p.repeat > 1 ? ", up to " + std::to_string(p.repeat) + " times" : "");
}

}  // namespace

std::string ScenarioSummary(const ScenarioSpec& spec) {
  std::vector<std::string> parts;
  switch (spec.family) {
    case Family::kDsb: {
      const ObjectTemplate& frog = spec.Object(spec.balance.frogs);
      parts.push_back(Plural(frog.count, "frog", "frogs") + " (" + RangeText(frog.mass_kg) + " kg each)");
      parts.push_back("the weights' masses");
      break;
    }
    case Family::kSs: {
      if (spec.stacking.orders.size() == 1) {
        std::vector<std::string> labels;
        for (const std::string& b : spec.stacking.orders[0]) labels.push_back(Label(spec, b));
        parts.push_back("the order " + Join(labels, " – "));
      } else {
        parts.push_back("one of " + std::to_string(spec.stacking.orders.size()) + " orders");
      }
      break;
    }
    case Family::kDpp: {
      std::vector<std::string> names;
      for (const PickPlaceSpec& s : spec.specifications) names.push_back(s.name);
      parts.push_back("specification " + Join(names, " or "));
      for (const PickPlaceSpec& s : spec.specifications)
        for (const PlacementSpec& p : s.place)
          if (p.alternatives.size() > 1) {
            std::vector<std::string> labels;
            for (const std::string& a : p.alternatives) labels.push_back(Label(spec, a));
            parts.push_back("one of " + Join(labels, ", ") + " into " + p.into);
          }
      break;
    }
  }
  parts.push_back("placements");
  std::string out = Join(parts, ", ");
  for (const PerturbationSpec& p : spec.perturbations) out += "; " + Perturbation(p);
  return out;
}

std::string ScenarioTableRow(const ScenarioSpec& spec) {
  const char* family = spec.family == Family::kDsb  ? "scale balancing"
                       : spec.family == Family::kSs ? "stacking"
                                                    : "pick-and-place";
  return "| `" + spec.name + ".yaml` | " + family + " | " + ScenarioSummary(spec) + " |";
}

}  // namespace tts::scenarios
