#pragma once
// Where over y to let x go when y already holds something (issue 13; tts.yaml release_clear_m):
// the policy's release waypoint against y is where the demos released, relative to y's top; it
// does not move aside for what already lies in y. In DSB Perturbed (more frogs, so three
// weights) the first two weights lay side by side along the beam in the pan's middle, filling
// its 8 cm along the beam, and the third fell off the far side (development seeds dsb_perturbed
// 2100, 2103, 2104, 2106). The expert spreads them along the pan's 16 cm across the beam.
// This rule does the same from perception: with objects perceived on y's top, x goes to the
// point of y's long centre line, kept `margin_m` inside its ends, that is farthest from them (up
// to `clear_m`), the nearer to the centre the better; with none, the policy's waypoint stands.
// Reads the perceived tops only.

#include <optional>
#include <vector>

#include <Eigen/Core>

namespace tts::policy {

// y's perceived top: its centre (xy), the yaw of its long side and its half sides.
struct TopRectangle {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double long_yaw_rad = 0;
  double half_long_m = 0, half_short_m = 0;
};

struct ReleaseSpotOptions {
  double clear_m = 0.05;   // enough room from the nearest occupant (more scores no better)
  double margin_m = 0.008; // x's footprint kept this far inside y's ends
  double inside_m = 0.01;  // an object counts as in y with its centre within y's top + this
  // y's top at least this elongated (1 - short / long side): a square's "long side" is any
  // direction (dpp's 16 x 16 cm boxes: on the development split the rule lost 12 of 30 DPP
  // episodes, cubes released beside the box), the pan's is 0.5.
  double min_elongation = 0.3;
};

// The objects (xy centres) lying in y's top rectangle.
std::vector<Eigen::Vector2d> Occupants(const TopRectangle& y, const std::vector<Eigen::Vector2d>& objects,
                                       const ReleaseSpotOptions& options);

// Where to release x (of half footprint x_half_m along y's long side) over y, or none when
// nothing lies in y (`occupants`, from Occupants), y is not elongated enough or has no room
// along its long side.
std::optional<Eigen::Vector2d> ReleaseSpot(const TopRectangle& y, double x_half_m,
                                           const std::vector<Eigen::Vector2d>& occupants,
                                           const ReleaseSpotOptions& options);

}  // namespace tts::policy
