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
// With grip classes (network.grip_classes) x and y are two classes each: a waypoint where the
// gripper acts (a grasp or a release follows at that pose) and one on the way (over x before
// the descent, over y before setting down). Against one anchor those two lie centimetres apart
// in height; a single offset regressed over both came out between them (dsb_seen seed 1000: the
// gripper closed 3.7 cm above the weight's centre, the predicted waypoint sinking with the TCP).

#include <vector>

#include <Eigen/Geometry>

#include "controllers/tts/policy/policy_input.h"

namespace tts::policy {

// Per step: class (its anchor: 0 TCP, 1 x, 2 y; see NumAnchorClasses), offset (3, kAnchorOffsetScale), cos 2d, sin 2d, opening
// (kPositionScale).
inline constexpr int kAnchoredSize = 7;
inline constexpr int kNumAnchors = 3;
// A class is an anchor (0 TCP, 1 x, 2 y); with grip classes also 3 (x, where the gripper acts)
// and 4 (y, where it acts). The TCP has one class: a waypoint against it where the gripper acts
// is a release away from y's top, which a class of its own let the policy pick over x before a
// grasp (tried: dsb_seen seed 1000 slid along beside the weight).
inline int NumAnchorClasses(bool grip_classes) { return grip_classes ? kNumAnchors + 2 : kNumAnchors; }
inline int AnchorOfClass(int c) { return c < kNumAnchors ? c : c - 2; }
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
  // x's longer side: its yaw (modulo a half turn) and how much longer it is than the short one
  // (0 for a square or a circle; perception/object_estimate.h).
  double long_yaw_x = 0, long_strength_x = 0;
};
// Throws std::invalid_argument on an object token of another size.
Anchors AnchorsOf(const Eigen::Isometry3d& tcp_now, const std::vector<float>& objects);

// The label of one step (kAnchoredSize numbers into `out`); `grip` (a waypoint where the gripper
// acts) picks x's or y's second class when `grip_classes`.
void EncodeAnchored(const Anchors& anchors, const PolicyAction& target, bool x_held, double radius_m, float* out,
                    bool grip_classes = false, bool grip = false);
// And back: a prediction (kAnchoredSize numbers, the class as its index) as a top-down pose.
PolicyAction DecodeAnchored(const Anchors& anchors, const float* out);

// The top-down yaw nearest to `yaw` whose pads close across a side of yaw `long_yaw` (the TCP's
// x along it): for a grasp of an elongated object, whose long side may not fit the hand.
double AcrossLongSide(double yaw, double long_yaw);

}  // namespace tts::policy
