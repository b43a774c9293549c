#include "harness/collect/episode_recorder.h"

#include <algorithm>
#include <stdexcept>

#include "common/relations/vocabulary.h"
#include "harness/episode/segmentation_labels.h"
#include "harness/world/world.h"
#include "robots/bullet/bullet_robot.h"
#include "scenarios/relations.h"
#include "scenarios/task.h"

namespace tts::collect {

std::vector<std::vector<int>> RecordedEpisode::relation_codes() const {
  std::vector<std::vector<int>> out;
  out.reserve(samples.size());
  for (const dataset::Sample& s : samples) out.push_back(s.relations);
  return out;
}

namespace {

dataset::ViewImages ViewFrom(const robots::CameraFrame& f) {
  dataset::ViewImages v;
  v.world_T_cam = f.world_T_cam;
  v.rgb = f.rgb;
  v.depth_m = f.depth_m;
  v.segmentation = f.segmentation;
  return v;
}

}  // namespace

EpisodeRecorder::EpisodeRecorder(dataset::Embodiment embodiment, int record_every)
    : embodiment_(embodiment), record_every_(std::max(1, record_every)) {}

void EpisodeRecorder::Begin(const episode::StepView& step) {
  const world::World& world = step.world;
  const scenarios::Task& task = step.task;
  dataset::DemoSpec& spec = episode_.spec;
  spec.scenario = task.spec().name;
  spec.seed = task.seed();
  spec.embodiment = embodiment_;
  const std::vector<robots::CameraFrame>& views = step.observation.views;
  if (views.size() != 2) throw std::runtime_error("a dataset needs exactly the two views");
  spec.width = views[0].rgb.width;
  spec.height = views[0].rgb.height;
  spec.third_person_K = views[0].K;
  spec.eye_in_hand_K = views[1].K;
  for (int o = 0; o < world.num_objects(); ++o) spec.object_names.push_back(world.object_spec(o).name);
  spec.relation_vocabulary = relations::Vocabulary();
  for (const auto& [x, y] : task.relevant_pairs()) spec.relation_pairs.push_back({x, y});
  for (const auto& p : spec.relation_pairs) {
    for (const std::string& name : {p.subject, p.object}) {
      if (std::any_of(spec.instances.begin(), spec.instances.end(),
                      [&](const dataset::Instance& i) { return i.name == name; }))
        continue;
      InstanceGeometry geometry;
      int object = -1;
      const uint16_t id = episode::InstanceSegId(world, task, name);
      if (name != relations::kGripper) {
        const scenarios::RelationEntity& e = task.relation_scene().Get(name);
        object = e.object;
        // A part without a segmentation id of its own: the part's box picks its pixels out of
        // its object's.
        if (!world.ObjectPartEntityId(object, name)) geometry.part_box = e.object_box;
      }
      spec.instances.push_back({name, id});
      instance_object_.push_back(object);
      episode_.instance_geometry.push_back(geometry);
    }
  }
  begun_ = true;
}

void EpisodeRecorder::OnStep(const episode::StepView& step, const controllers::Action* label) {
  if (steps_++ % record_every_ != 0) return;
  if (!begun_) Begin(step);
  const world::World& world = step.world;
  const dataset::DemoSpec& spec = episode_.spec;
  if (world.num_objects() != static_cast<int>(spec.object_names.size()))
    throw std::runtime_error(spec.scenario + ": objects were added while the episode ran; a demo's objects are fixed");
  const controllers::Observation& obs = step.observation;
  dataset::Sample s;
  s.third_person = ViewFrom(obs.views[0]);
  s.eye_in_hand = ViewFrom(obs.views[1]);
  if (s.third_person.segmentation.empty() || s.eye_in_hand.segmentation.empty())
    throw std::runtime_error("a dataset needs segmentation (RunOptions::force_segmentation)");
  if (embodiment_ == dataset::Embodiment::kRobot) {
    s.joint_pos_rad = obs.robot.q;
    s.joint_vel_radps = obs.robot.dq;
    const controllers::Action& a = label ? *label : step.action;
    s.action = dataset::Action{a.base_T_tcp_target, a.gripper_width_m};
  }
  s.base_T_tcp = obs.robot.base_T_tcp;
  s.gripper_width_m = obs.robot.gripper_width_m;
  for (int o = 0; o < world.num_objects(); ++o) s.world_T_objects.push_back(world.ObjectPose(o));
  for (const relations::Triplet& t : step.task.TrueRelations(world.SceneSnapshot()))
    s.relations.push_back(relations::Code(t.relation));
  std::vector<Eigen::Isometry3d> poses;
  const Eigen::Isometry3d world_T_tcp = world.config().world_T_robot_base * obs.robot.base_T_tcp;
  for (int object : instance_object_) poses.push_back(object < 0 ? world_T_tcp : world.ObjectPose(object));
  episode_.samples.push_back(std::move(s));
  episode_.instance_poses.push_back(std::move(poses));
}

}  // namespace tts::collect
