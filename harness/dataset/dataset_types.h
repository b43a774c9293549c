#pragma once
// What one demonstration holds, as the dataset writer takes it and the reader gives it back.
// The on-disk layout (HDF5, robomimic/LIBERO style) is documented in docs/dataset.md.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "harness/rig/embodiment.h"
#include "robots/camera_frame.h"
#include "robots/robot_backend.h"

namespace tts::dataset {

// Bumped whenever the layout of docs/dataset.md changes incompatibly.
constexpr int kFormatVersion = 2;

// Who the demonstrator is: "robot" | "human" (harness/rig/embodiment.h).
using rig::Embodiment;
using rig::EmbodimentFromString;
using rig::ToString;

// An ordered pair of instances whose relation the table records, e.g. (red_block, yellow_block).
struct RelationPair {
  std::string subject;
  std::string object;
  bool operator==(const RelationPair& o) const { return subject == o.subject && object == o.object; }
};

// A segment where the relation of (subject, object) changed from relation_from to relation_to,
// over frames [frame_start, frame_end] (inclusive, sample indices of the demo).
struct Transition {
  int frame_start = 0;
  int frame_end = 0;
  std::string subject;
  std::string relation_from;
  std::string relation_to;
  std::string object;
  bool operator==(const Transition& o) const {
    return frame_start == o.frame_start && frame_end == o.frame_end && subject == o.subject &&
           relation_from == o.relation_from && relation_to == o.relation_to && object == o.object;
  }
};

// An instance the relation pairs name, and the id its pixels carry in the segmentation
// images. A part of a bigger object (a scale's pan) carries its object's id.
struct Instance {
  std::string name;
  uint16_t seg_id = 0;
  bool operator==(const Instance& o) const { return name == o.name && seg_id == o.seg_id; }
};

// What is fixed over a demo; given to DatasetWriter::BeginDemo.
struct DemoSpec {
  std::string scenario;
  uint64_t seed = 0;
  Embodiment embodiment = Embodiment::kRobot;
  bool annotated = false;  // the only demos whose relation labels a learner may use
  int width = 128;         // stored image size, pixels, both views
  int height = 128;
  std::vector<std::string> object_names;         // order of Sample::world_T_objects (>= 1)
  std::vector<RelationPair> relation_pairs;      // order of Sample::relations (>= 1)
  std::vector<std::string> relation_vocabulary;  // relation code i means vocabulary[i]
  std::vector<Instance> instances;               // every name in relation_pairs, once
  // Pinhole intrinsics of the stored images (width/height = the stored size).
  robots::Intrinsics third_person_K, eye_in_hand_K;
};

// A demo as the reader lists it: its spec, its length and its transitions.
struct DemoInfo {
  std::string name;  // "demo_K"
  int index = 0;     // K
  DemoSpec spec;
  int num_samples = 0;
  std::vector<Transition> transitions;
};

struct ViewImages {
  Eigen::Isometry3d world_T_cam = Eigen::Isometry3d::Identity();  // OpenCV camera frame
  robots::RgbImage rgb;
  robots::DepthImage depth_m;              // metres along the optical axis, 0 = no hit
  robots::SegmentationImage segmentation;  // instance ids, robots::kBackgroundId = none
};

// The commanded action of a robot demo at a frame.
struct Action {
  Eigen::Isometry3d base_T_tcp_target = Eigen::Isometry3d::Identity();
  double gripper_width_m = 0.0;
};

// One frame of a demo.
struct Sample {
  ViewImages third_person;
  ViewImages eye_in_hand;
  robots::Vector7d joint_pos_rad = robots::Vector7d::Zero();
  robots::Vector7d joint_vel_radps = robots::Vector7d::Zero();
  Eigen::Isometry3d base_T_tcp = Eigen::Isometry3d::Identity();
  double gripper_width_m = 0.0;
  std::optional<Action> action;                    // present iff the demo's embodiment is robot
  std::vector<Eigen::Isometry3d> world_T_objects;  // DemoSpec::object_names order
  std::vector<int> relations;                      // codes into relation_vocabulary, per pair
};

// Point tracks of one transition segment in one view: Q points seeded inside the masks of the
// transition's subject (instance 0) and object (instance 1) at the segment's first frame,
// followed over its L = frame_end - frame_start + 1 frames. uv in pixels (u right, v down,
// pixel centres at +0.5), flat row-major (L, Q, 2); flags (L, Q).
struct ViewTracks {
  int frames = 0;                   // L
  int points = 0;                   // Q
  std::vector<int8_t> instance;     // (Q) 0 = subject, 1 = object
  std::vector<float> gt_uv;         // ground truth: object-fixed points projected
  std::vector<uint8_t> gt_visible;  // in the image and not occluded (depth test)
  std::vector<float> lk_uv;         // the image tracker (pyramidal Lucas-Kanade)
  std::vector<uint8_t> lk_tracked;  // still tracked (forward-backward check passed so far)
  bool operator==(const ViewTracks& o) const {
    return frames == o.frames && points == o.points && instance == o.instance && gt_uv == o.gt_uv &&
           gt_visible == o.gt_visible && lk_uv == o.lk_uv && lk_tracked == o.lk_tracked;
  }
};

// Both views' tracks of transition `transition` (an index into DemoInfo::transitions).
struct SegmentTracks {
  int transition = 0;
  ViewTracks third_person, eye_in_hand;
  bool operator==(const SegmentTracks& o) const {
    return transition == o.transition && third_person == o.third_person && eye_in_hand == o.eye_in_hand;
  }
};

// Pose as stored: x, y, z (m), qw, qx, qy, qz (unit quaternion, qw >= 0).
Eigen::Matrix<double, 7, 1> PoseToVector(const Eigen::Isometry3d& T);
Eigen::Isometry3d PoseFromVector(const double* v);

}  // namespace tts::dataset
