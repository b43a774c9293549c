#pragma once
// The Action Policy's `output: anchored` (issue 13): the waypoint of `output: waypoint` (where
// the demo's motion heads next, harness/learn/waypoint_labels.h) expressed against an anchor the
// policy picks, so that a grasp lands where perception puts x rather than where a regression
// from the images does:
//  - the anchor: the TCP, x's top or y's top as perceived (the object token's centres,
//    perception/object_estimate.h), a hard choice (cross-entropy in training, the most likely
//    one when running); an anchor not perceived is never chosen;
//  - the position: the offset from that anchor in the base frame;
//  - the yaw (the TCP pointing down): at x relative to the yaw of x's sides (the grasp turns with
//    the block), at the TCP or y relative to the TCP's; as (cos 2d, sin 2d), the hand being the
//    same after a half turn;
//  - the opening.
// Labels: the anchor is the perceived top nearest to the waypoint in xy within radius_m, x left
// out while it is held (the commanded opening closed: x moves with the hand, so a waypoint
// against it would move with it), else the TCP.

#include <vector>

#include <Eigen/Geometry>

#include "controllers/tts/policy/policy_input.h"

namespace tts::policy {

// Per step: anchor (0 TCP, 1 x, 2 y), offset (3, kAnchorOffsetScale), cos 2d, sin 2d, opening
// (kPositionScale).
inline constexpr int kAnchoredSize = 7;
inline constexpr int kNumAnchors = 3;
// Scale of the offsets from an anchor (1 = 5 cm): finer than kPositionScale, the grasp's offset
// being the number that matters most.
inline constexpr double kAnchorOffsetScale = 20.0;

enum Anchor { kAnchorTcp = 0, kAnchorX = 1, kAnchorY = 2 };

// Where each anchor is (base frame) and whether it is perceived, from a policy input's object
// token (`objects`: 2 x kObjectFeatures, policy_input.h) and the TCP the input was taken at.
struct Anchors {
  Eigen::Vector3d position[kNumAnchors];
  bool seen[kNumAnchors] = {true, false, false};
  double yaw[kNumAnchors] = {0, 0, 0};  // the yaw the rotation is relative to
};
// Throws std::invalid_argument on an object token of another size.
Anchors AnchorsOf(const Eigen::Isometry3d& tcp_now, const std::vector<float>& objects);

// The label of one step (kAnchoredSize numbers into `out`).
void EncodeAnchored(const Anchors& anchors, const PolicyAction& target, bool x_held, double radius_m, float* out);
// And back: a prediction (kAnchoredSize numbers, the anchor as its index) as a top-down pose.
PolicyAction DecodeAnchored(const Anchors& anchors, const float* out);

}  // namespace tts::policy
