#pragma once
// Records an episode for a dataset while it runs: hooked to RunOptions::on_step, it keeps
// every recorded control step as a dataset::Sample (both views' images, camera poses,
// proprioception, the action for a robot, the true object poses and relation table) and,
// for the point tracks, the pose of every relation instance. Frames stay in memory until the
// episode ends (about 300 KB per frame at 128x128, a few hundred MB for a long episode):
// only a successful demo is written, and its tracks need its frames.

#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "harness/dataset/dataset_types.h"
#include "harness/episode/episode_runner.h"
#include "scenarios/geometry.h"

namespace tts::collect {

// What the tracks need about an instance beyond its segmentation id.
struct InstanceGeometry {
  // A part of a bigger object without a segmentation id of its own: its box in the object's
  // frame. Only pixels whose 3-D point falls in it belong to the instance. (The scale's pans
  // have their own ids, ObjectSpec::part_segments, and need none.)
  std::optional<scenarios::Aabb> part_box;
};

struct RecordedEpisode {
  dataset::DemoSpec spec;  // embodiment, size, names, pairs, instances, intrinsics
  std::vector<dataset::Sample> samples;
  // instance_poses[t][i]: world_T_instance of spec.instances[i] at sample t (an object's
  // pose; a pan's beam; the gripper's TCP frame).
  std::vector<std::vector<Eigen::Isometry3d>> instance_poses;
  std::vector<InstanceGeometry> instance_geometry;  // spec.instances order
  std::vector<std::vector<int>> relation_codes() const;
};

class EpisodeRecorder {
 public:
  // Records every `record_every`-th control step. Human demos store no action and zeros for
  // the joints (a human has none; the hand's pose and aperture are in tcp_pose/gripper_width).
  EpisodeRecorder(dataset::Embodiment embodiment, int record_every);

  // `label`, when given, is recorded as the step's action instead of the one the robot was
  // sent (noisy_demonstrator.h).
  void OnStep(const episode::StepView& step, const controllers::Action* label = nullptr);
  // Throws std::runtime_error if the episode's objects changed while it ran (a perturbation
  // added some): a demo's object set is fixed.
  const RecordedEpisode& episode() const { return episode_; }
  RecordedEpisode& episode() { return episode_; }

 private:
  void Begin(const episode::StepView& step);

  dataset::Embodiment embodiment_;
  int record_every_;
  int steps_ = 0;
  bool begun_ = false;
  std::vector<int> instance_object_;  // world object index per instance, -1: the gripper
  RecordedEpisode episode_;
};

}  // namespace tts::collect
