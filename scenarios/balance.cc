#include "scenarios/balance.h"

#include <cmath>
#include <limits>

#include "scenarios/geometry.h"

namespace tts::scenarios {
namespace {

// Dimensions of the parts (m), chosen so the beam clears the stand up to ~0.5 rad of tilt.
constexpr double kBarWidth = 0.02;       // across the beam (x)
constexpr double kBarThickness = 0.012;  // centred on the pivot
constexpr double kTrayWall = 0.006;      // floor and rim thickness
constexpr double kPostWidth = 0.02;
constexpr double kYokeDrop = 0.04;     // yoke crossbar top below the pivot
constexpr double kUprightGap = 0.013;  // bar side to upright inner face

}  // namespace

BalanceModel MakeBalance(const BalanceSpec& s) {
  BalanceModel m;
  const double L = s.arm_length_m;
  const Eigen::Vector3d pivot(s.position_m.x(), s.position_m.y(), s.pivot_height_m);
  m.pivot_world = pivot;
  m.axis_world = Eigen::Vector3d::UnitX();

  // Beam: frame at the pivot, y along the beam, z up.
  world::ObjectSpec& beam = m.beam;
  beam.name = "scale_beam";
  beam.mass_kg = s.beam_mass_kg;
  beam.com_m = Eigen::Vector3d(0, 0, -s.com_below_pivot_m);
  beam.angular_damping = s.angular_damping;
  beam.pose.translation() = pivot;
  beam.parts.push_back(BoxPart({kBarWidth, 2 * L, kBarThickness}, {0, 0, 0}, s.beam_rgba));
  beam.part_segments.push_back("");  // the bar: the beam's own id
  const double floor_bottom = kBarThickness / 2;
  m.tray_floor_height_m = floor_bottom + kTrayWall;
  const Eigen::Vector2d in = s.tray_inner_m;  // x across, y along
  const Eigen::Vector2d out = in + Eigen::Vector2d::Constant(2 * kTrayWall);
  const double rim_z = m.tray_floor_height_m + s.tray_rim_m / 2;
  for (const double side : {1.0, -1.0}) {  // +y: left pan
    const double y = side * L;
    beam.parts.push_back(BoxPart({out.x(), out.y(), kTrayWall}, {0, y, floor_bottom + kTrayWall / 2}, s.beam_rgba));
    beam.parts.push_back(
        BoxPart({out.x(), kTrayWall, s.tray_rim_m}, {0, y + (in.y() + kTrayWall) / 2, rim_z}, s.beam_rgba));
    beam.parts.push_back(
        BoxPart({out.x(), kTrayWall, s.tray_rim_m}, {0, y - (in.y() + kTrayWall) / 2, rim_z}, s.beam_rgba));
    beam.parts.push_back(BoxPart({kTrayWall, in.y(), s.tray_rim_m}, {(in.x() + kTrayWall) / 2, y, rim_z}, s.beam_rgba));
    beam.parts.push_back(
        BoxPart({kTrayWall, in.y(), s.tray_rim_m}, {-(in.x() + kTrayWall) / 2, y, rim_z}, s.beam_rgba));
    // The pan's floor and rims are an instance of their own in the segmentation images.
    beam.part_segments.resize(beam.parts.size(), side > 0 ? "left_pan" : "right_pan");

    RelationEntity pan;
    pan.name = side > 0 ? "left_pan" : "right_pan";
    pan.container = true;
    pan.object_T_interior.translation() << 0, y, m.tray_floor_height_m;
    pan.interior_size_m << in.x(), in.y(), s.tray_rim_m;
    Aabb box;
    box.min << -out.x() / 2, y - out.y() / 2, floor_bottom;
    box.max << out.x() / 2, y + out.y() / 2, m.tray_floor_height_m + s.tray_rim_m;
    pan.object_box = box;
    (side > 0 ? m.left_pan : m.right_pan) = pan;
  }

  // Stand: static; frame on the table under the pivot. Base plate, post, and a yoke whose two
  // uprights flank the bar at the pivot.
  world::ObjectSpec& stand = m.stand;
  stand.name = "scale_stand";
  stand.mass_kg = 0.0;
  stand.pose.translation() << pivot.x(), pivot.y(), 0.0;
  const double h = s.pivot_height_m;
  const double base_t = 0.012;
  const double post_top = h - kYokeDrop - 0.01;
  const double upright_x = kBarWidth / 2 + kUprightGap + 0.004;
  stand.parts.push_back(BoxPart({0.12, 0.10, base_t}, {0, 0, base_t / 2}, s.stand_rgba));
  stand.parts.push_back(
      BoxPart({kPostWidth, kPostWidth, post_top - base_t}, {0, 0, (post_top + base_t) / 2}, s.stand_rgba));
  stand.parts.push_back(BoxPart({2 * upright_x + 0.008, kPostWidth, 0.01}, {0, 0, post_top + 0.005}, s.stand_rgba));
  for (const double side : {1.0, -1.0})
    stand.parts.push_back(BoxPart({0.008, kPostWidth, h + 0.015 - post_top},
                                  {side * upright_x, 0, (h + 0.015 + post_top) / 2}, s.stand_rgba));
  return m;
}

double PredictedTilt(const BalanceSpec& s, double left_kg, double right_kg, double load_height_m) {
  const double floor = kBarThickness / 2 + kTrayWall;
  const double h = floor + load_height_m;
  const double restoring = s.beam_mass_kg * s.com_below_pivot_m - (left_kg + right_kg) * h;
  if (restoring <= 0) return std::copysign(M_PI / 2, right_kg - left_kg);  // tips over
  return std::atan(s.arm_length_m * (right_kg - left_kg) / restoring);
}

std::optional<std::vector<int>> BalancingSubset(const BalanceSpec& s, double left_kg,
                                                const std::vector<double>& weights_kg, double load_height_m) {
  const int n = static_cast<int>(weights_kg.size());
  double best = std::numeric_limits<double>::infinity();
  unsigned best_mask = 0;
  for (unsigned mask = 0; mask < (1u << n); ++mask) {
    double right = 0;
    for (int i = 0; i < n; ++i)
      if (mask & (1u << i)) right += weights_kg[i];
    const double tilt = std::abs(PredictedTilt(s, left_kg, right, load_height_m));
    if (tilt < best) {
      best = tilt;
      best_mask = mask;
    }
  }
  if (best > s.solvable_margin * s.level_tolerance_rad) return std::nullopt;
  std::vector<int> subset;
  for (int i = 0; i < n; ++i)
    if (best_mask & (1u << i)) subset.push_back(i);
  return subset;
}

}  // namespace tts::scenarios
