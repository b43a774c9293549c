#pragma once
// Where a perceived instance is and how it is turned, from its masks and depth in every view
// and the cameras' poses (what a robot with calibrated depth cameras knows; issue 13): the mask
// pixels of all views back-projected into one point cloud in the base frame, then
//  - its top: the points within top_band_m of the highest (the 95th percentile of height),
//  - the smallest rectangle around the top's points in xy (2nd to 98th percentile extents,
//    turns of 1 degree): the yaw of its sides (a block's, modulo 90 degrees) and of its longer
//    side (modulo 180), each with a strength in [0, 1] (how much larger the worst turn's
//    rectangle is; how much shorter the short side is than the long: 0 for a circle, a square),
//  - the top's centre (for a block its xy centre, for a bin its rim's centre) as that
//    rectangle's middle, and its height.
// The mean of all pixels (the LTP's geometry) sits nearer the camera and lower than the centre,
// and follows whichever view sees the object largest (the eye-in-hand one, close up, often sees
// only part of it); the extent of the union does not.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "controllers/tts/perception/instance_view.h"

namespace tts::perception {

struct ObjectEstimate {
  bool seen = false;
  int points = 0;                                // back-projected pixels, all views
  Eigen::Vector3d top_centre = Eigen::Vector3d::Zero();  // base frame, m
  double top_radius_m = 0;                       // RMS distance of the top's points from its centre
  double yaw4_rad = 0, strength4 = 0;            // in (-pi/4, pi/4]
  double yaw2_rad = 0, strength2 = 0;            // in (-pi/2, pi/2]
  double half_long_m = 0, half_short_m = 0;      // that rectangle's half sides (long: along yaw2)
};

// `instances[k]` are the perceived instances of views[k]; the instance is looked up by label.
ObjectEstimate EstimateObject(const std::vector<robots::CameraFrame>& views,
                              const std::vector<std::vector<InstanceView>>& instances, const std::string& label,
                              double top_band_m = 0.006);

// An angle folded into (-period/2, period/2].
double FoldAngle(double a, double period);

}  // namespace tts::perception
