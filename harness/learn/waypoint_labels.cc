#include "harness/learn/waypoint_labels.h"

#include <cmath>

#include <Eigen/Geometry>

namespace tts::learn {
namespace {

bool Moved(const dataset::Action& a, const dataset::Action& b, const WaypointThresholds& t) {
  const double d = (a.base_T_tcp_target.translation() - b.base_T_tcp_target.translation()).norm();
  const double angle = Eigen::AngleAxisd(a.base_T_tcp_target.rotation().transpose() * b.base_T_tcp_target.rotation()).angle();
  return d > t.still_m || std::abs(angle) > t.still_rad;
}

bool OpeningChanges(const std::vector<dataset::Action>& actions, int f, const WaypointThresholds& t) {
  return f >= 1 && std::abs(actions[f].gripper_width_m - actions[f - 1].gripper_width_m) > t.opening_m;
}

}  // namespace

std::vector<int> WaypointFrames(const std::vector<dataset::Action>& actions, const WaypointThresholds& t) {
  std::vector<int> out;
  for (size_t f = 1; f < actions.size(); ++f) {
    const bool opening = OpeningChanges(actions, static_cast<int>(f), t);
    const bool hold_starts = !Moved(actions[f - 1], actions[f], t) && f >= 2 && Moved(actions[f - 2], actions[f - 1], t);
    if (opening || hold_starts) out.push_back(static_cast<int>(f));
  }
  return out;
}

std::vector<bool> GripWaypoints(const std::vector<dataset::Action>& actions, const std::vector<int>& waypoint_frames,
                                const WaypointThresholds& t) {
  std::vector<bool> out(waypoint_frames.size(), false);
  for (size_t w = 0; w < waypoint_frames.size(); ++w) {
    const int f = waypoint_frames[w];
    if (OpeningChanges(actions, f, t)) {
      out[w] = true;
    } else if (w + 1 < waypoint_frames.size()) {
      const int g = waypoint_frames[w + 1];
      out[w] = OpeningChanges(actions, g, t) && !Moved(actions[f], actions[g], t);
    }
  }
  return out;
}

std::vector<int> NextWaypointPerFrame(const std::vector<int>& waypoint_frames, int num_frames) {
  std::vector<int> out(num_frames, num_frames - 1);
  size_t w = 0;
  for (int f = 0; f < num_frames; ++f) {
    while (w < waypoint_frames.size() && waypoint_frames[w] <= f) ++w;
    if (w < waypoint_frames.size()) out[f] = waypoint_frames[w];
  }
  return out;
}

}  // namespace tts::learn
