#pragma once
// DSB's two-pan balance: a beam (a bar with a rimmed tray at each end) on a hinge above a
// static stand, and the statics that say which loads balance it.
//
// Statics: with beam mass M whose centre of mass is d below the pivot, loads m_l, m_r at
// arm length L whose centres are h above the pivot (in the beam frame), the beam is at rest
// where  tan(a) = L (m_r - m_l) / (M d - (m_l + m_r) h)  with a > 0 raising the left pan
// (it goes down under a heavier left load). Stable while M d > (m_l + m_r) h.

#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "harness/world/world.h"
#include "scenarios/relations.h"
#include "scenarios/scenario_spec.h"

namespace tts::scenarios {

struct BalanceModel {
  world::ObjectSpec beam;   // "scale_beam": bar + two trays; hinge through `pivot`
  world::ObjectSpec stand;  // "scale_stand": static base, post and yoke
  Eigen::Vector3d pivot_world = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis_world = Eigen::Vector3d::UnitX();
  // The pans as containers of the beam (object index still unset).
  RelationEntity left_pan, right_pan;
  double tray_floor_height_m = 0.0;  // tray floor top above the pivot, beam frame
};

BalanceModel MakeBalance(const BalanceSpec& spec);

// Equilibrium hinge angle (rad, > 0 raises the left pan) for point loads at the tray centres
// whose centres of mass are `load_height_m` above the tray floor.
double PredictedTilt(const BalanceSpec& spec, double left_kg, double right_kg, double load_height_m);

// A subset (indices into weights_kg) that brings the predicted tilt with `left_kg` in the left
// pan within spec.solvable_margin * spec.level_tolerance_rad, the one closest to level; none if
// no subset does. The empty subset counts (no frogs: nothing to add).
std::optional<std::vector<int>> BalancingSubset(const BalanceSpec& spec, double left_kg,
                                                const std::vector<double>& weights_kg, double load_height_m);

}  // namespace tts::scenarios
