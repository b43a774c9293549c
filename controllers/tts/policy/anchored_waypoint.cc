#include "controllers/tts/policy/anchored_waypoint.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace tts::policy {

Anchors AnchorsOf(const Eigen::Isometry3d& tcp_now, const std::vector<float>& objects) {
  if (objects.size() != 2 * static_cast<size_t>(kObjectFeatures))
    throw std::invalid_argument("anchored waypoint: the object token has " + std::to_string(objects.size()) +
                                " numbers, expected " + std::to_string(2 * kObjectFeatures));
  Anchors a;
  const double tcp_yaw = TcpYaw(tcp_now.rotation());
  a.position[kAnchorTcp] = tcp_now.translation();
  a.yaw[kAnchorTcp] = a.yaw[kAnchorY] = tcp_yaw;
  for (int i = 0; i < 2; ++i) {
    const float* f = &objects[static_cast<size_t>(i) * kObjectFeatures];
    const int anchor = i == 0 ? kAnchorX : kAnchorY;
    a.seen[anchor] = f[0] > 0.5f;
    a.position[anchor] = tcp_now.translation() + Eigen::Vector3d(f[1], f[2], f[3]) / kPositionScale;
  }
  // x's sides (feature 6: their yaw relative to the TCP's, folded to +-45 degrees).
  a.yaw[kAnchorX] = tcp_yaw + objects[6];
  // Its longer side (feature 8: relative to the TCP's yaw, folded to +-90 degrees; 9: strength).
  a.long_yaw_x = tcp_yaw + objects[8];
  a.long_strength_x = objects[9];
  return a;
}

double AcrossLongSide(double yaw, double long_yaw) {
  // The pads close along (-sin yaw, cos yaw): across the long side with the TCP's x along it.
  return long_yaw + M_PI * std::round((yaw - long_yaw) / M_PI);
}

void EncodeAnchored(const Anchors& anchors, const PolicyAction& target, bool x_held, double radius_m, float* out,
                    bool grip_classes, bool grip) {
  const Eigen::Vector3d p = target.base_T_tcp_target.translation();
  int anchor = kAnchorTcp;
  double nearest = radius_m;
  for (int k : {kAnchorX, kAnchorY}) {
    if (!anchors.seen[k] || (k == kAnchorX && x_held)) continue;
    const double d = (p - anchors.position[k]).head<2>().norm();
    if (d < nearest) {
      nearest = d;
      anchor = k;
    }
  }
  out[0] = static_cast<float>(anchor + (grip_classes && grip && anchor != kAnchorTcp ? 2 : 0));
  const Eigen::Vector3d offset = p - anchors.position[anchor];
  for (int i = 0; i < 3; ++i) out[1 + i] = static_cast<float>(kAnchorOffsetScale * offset[i]);
  const double d = TcpYaw(target.base_T_tcp_target.rotation()) - anchors.yaw[anchor];
  out[4] = static_cast<float>(std::cos(2 * d));
  out[5] = static_cast<float>(std::sin(2 * d));
  out[6] = static_cast<float>(kPositionScale * target.gripper_width_m);
}

PolicyAction DecodeAnchored(const Anchors& anchors, const float* out) {
  const int c = static_cast<int>(std::lround(out[0]));
  if (c < 0 || c >= NumAnchorClasses(true))
    throw std::invalid_argument("anchored waypoint: class " + std::to_string(out[0]) + ", expected 0 to " +
                                std::to_string(NumAnchorClasses(true) - 1));
  const int anchor = AnchorOfClass(c);
  PolicyAction a;
  a.base_T_tcp_target.translation() =
      anchors.position[anchor] + Eigen::Vector3d(out[1], out[2], out[3]) / kAnchorOffsetScale;
  const double yaw = anchors.yaw[anchor] + 0.5 * std::atan2(out[5], out[4]);
  a.base_T_tcp_target.linear() = TopDownRotation(yaw);
  a.gripper_width_m = std::max(0.0, out[6] / kPositionScale);
  return a;
}

}  // namespace tts::policy
