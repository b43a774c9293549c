#pragma once
// The Action Policy's input and output as plain data (issue 13; paper Sec. IV-C), free of
// LibTorch, shared by training (harness/learn/policy_examples.h) and the TTS controller so both
// build exactly the same numbers:
//  - per view the image with the masks of the subgoal's subject x and object y as two more
//    channels (the instances referred to by their masks),
//  - proprioception (TCP pose, gripper opening, joints),
//  - the subgoal: r -> r' and, for x and y, the LTP's per-view geometry of their masks (box,
//    depth statistics, 3-D centroid and height extent from depth and the camera pose) and their
//    centroid relative to the TCP,
//  - the track prior: per view the Track Predictor's displacement of every point over its
//    horizon, in fixed slots (x's points first, y's second).
// The output is an action chunk: for steps t .. t+K-1 the TCP target relative to the TCP now,
// its rotation (first two columns of the rotation matrix) and the gripper opening.
// Frames: positions in the robot base frame, which is the world frame of the simulated scene
// (its base is at the origin); on a real robot the camera poses are calibrated against the base.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "controllers/tts/perception/instance_view.h"
#include "controllers/tts/perception/object_estimate.h"
#include "controllers/tts/track/track_input.h"
#include "robots/camera_frame.h"
#include "robots/robot_backend.h"

namespace tts::policy {

inline constexpr int kNumViews = 2;       // third_person, eye_in_hand
inline constexpr int kImageChannels = 5;  // R, G, B, mask of x, mask of y
// TCP position (3), rotation (6), opening (1), joints (7). No velocities: with them the policy
// copies the current motion and never starts from rest (measured, docs/policy.md).
inline constexpr int kProprioSize = 17;
inline constexpr int kGeometrySize = 15;  // per instance and view: relation::kGeometrySize
inline constexpr int kActionSize = 10;    // per chunk step: position (3), rotation (6), opening (1)
inline constexpr int kTrackChannels = 3;  // per point and step: du, dv (scaled), visibility
// Per instance (x, then y), from perception/object_estimate.h: seen, its top's centre relative to
// the TCP (3, scaled), the top's height (scaled), radius (scaled), the yaw of its sides and of
// its long axis relative to the TCP's yaw (folded to +-45 and +-90 degrees) with their strengths.
inline constexpr int kObjectFeatures = 10;
// Scale of positions and openings in the network (1 = 10 cm) and of track displacements (px).
inline constexpr double kPositionScale = 10.0;
inline constexpr double kTrackScalePx = 16.0;

// 2 x (2 views x geometry) + x and y relative to the TCP (2 x 3, scaled) + their visibility (2)
// + one-hot r and r'.
int SubgoalSize();
// Where in the subgoal numbers x's position relative to the TCP starts (y's follows, then the
// two visibility flags): the policy's head can express targets relative to x or y.
inline constexpr int kSubgoalRelativeOffset = 2 * kNumViews * kGeometrySize;

struct PolicyInput {
  int image_px = 0;
  std::vector<uint8_t> images;  // kNumViews x px x px x kImageChannels (channel last)
  std::vector<float> proprio;   // kProprioSize
  std::vector<float> subgoal;   // SubgoalSize()
  // kNumViews x points x horizon x kTrackChannels; empty when the policy takes no track prior.
  std::vector<float> track;
  std::vector<float> objects;  // 2 x kObjectFeatures (x, y); empty without object_estimates
  // output: anchored, when running: the anchors (TCP, x, y) the controller allows besides the
  // perceived ones; empty: all. Not a network input.
  std::vector<bool> anchors_allowed;
  // With object_estimates: the estimates of x and y `objects` was made from, for the
  // controller's rules (tts_controller.cc). Not a network input.
  std::array<perception::ObjectEstimate, 2> estimates;
};

// The subgoal a step pursues: (x, r -> r', y) with r the relation perceived when it was issued.
struct SubgoalSpec {
  std::string subject, object;
  int relation_from = 0, relation_to = 0;  // codes, common/relations/vocabulary.h
};

// One decoded chunk step.
struct PolicyAction {
  Eigen::Isometry3d base_T_tcp_target = Eigen::Isometry3d::Identity();
  double gripper_width_m = 0;
};

// The first two columns of a rotation, and back (Gram-Schmidt; a degenerate input gives the
// identity).
std::array<float, 6> RotationTo6d(const Eigen::Matrix3d& R);
Eigen::Matrix3d RotationFrom6d(const float* r6);

// The track prior's points of one view: up to points/2 seeds in each mask
// (common/vision/point_seeds.h), x's in slots [0, points/2), y's in [points/2, points).
track::TrackViewInput SeedTrackView(const robots::CameraFrame& frame, const perception::Mask& mask_x,
                                    const perception::Mask& mask_y, int points);

// Builds the input. `instances[k]` are the perceived instances of views[k]; x and y are looked
// up by label (an instance not perceived in a view gives an empty mask and zero geometry there).
// `track_in`/`track_out` (both or neither) are the Track Predictor's input and prediction for
// this frame; with neither, `track` stays empty. `objects` is filled only with object_estimates
// (a policy without the object token does not pay for them); with `y_third_person` y's comes
// from the third-person view (views[0]) alone when it sees y (PolicyNetworkConfig::y_estimate).
// Throws std::invalid_argument on a view count other than kNumViews or images of another size
// than image_px.
PolicyInput BuildPolicyInput(const std::vector<robots::CameraFrame>& views,
                             const std::vector<std::vector<perception::InstanceView>>& instances,
                             const robots::RobotState& robot, const SubgoalSpec& subgoal, int image_px,
                             const track::TrackInput* track_in = nullptr, const track::TrackOutput* track_out = nullptr,
                             bool object_estimates = false, bool y_third_person = false);

// The proprioception numbers of a robot state.
std::vector<float> ProprioOf(const robots::RobotState& robot);

// The training target of one chunk step: `target` relative to `tcp_now` (kActionSize numbers):
// its position relative to the TCP's, its rotation in the base frame or, with
// `relative_rotation`, relative to the TCP's (tcp_now.R^T target.R), of a turn about the TCP's z
// more than 90 degrees the equal grasp turned by 180 (the hand is symmetric).
void EncodeAction(const Eigen::Isometry3d& tcp_now, const PolicyAction& target, float* out,
                  bool relative_rotation = false);
// And back: one chunk step of a network output, given the TCP when the input was taken.
PolicyAction DecodeAction(const Eigen::Isometry3d& tcp_now, const float* out, bool relative_rotation = false);

// The yaw of a TCP rotation: the heading of its x axis in the base frame.
double TcpYaw(const Eigen::Matrix3d& R);
// The top-down TCP rotation (the gripper pointing down, z along -z of the base) of that yaw.
Eigen::Matrix3d TopDownRotation(double yaw);

// The masks of x and y in one view (perceived instances by label), view-sized.
void SubgoalMasks(const robots::CameraFrame& frame, const std::vector<perception::InstanceView>& instances,
                  const SubgoalSpec& subgoal, perception::Mask* mask_x, perception::Mask* mask_y);

}  // namespace tts::policy
