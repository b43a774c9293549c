#include "harness/learn/policy_examples.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "common/config/data_path.h"
#include "common/relations/vocabulary.h"
#include "controllers/tts/perception/object_estimate.h"
#include "controllers/tts/perception/perception_stand_in.h"
#include "controllers/tts/planner/instruction_grammar.h"
#include "controllers/tts/planner/triplet_generator.h"
#include "controllers/tts/relation/relation_monitor.h"
#include "controllers/tts/track/track_model.h"
#include "harness/learn/ltp_examples.h"
#include "harness/learn/track_examples.h"
#include "harness/learn/waypoint_labels.h"

namespace tts::learn {
namespace {

constexpr int kCheckEvery = 5;  // the TTS loop's relation-check cadence (15 Hz / 5 = 3 per s)
constexpr int kFlagWindow = 2;  // the only_ltp monitor's window (controllers/configs/tts.yaml)

std::vector<std::string> Nouns(const dataset::DemoInfo& demo) {
  std::vector<std::string> nouns;
  for (const auto& inst : demo.spec.instances) nouns.push_back(inst.name);
  return nouns;
}

std::vector<SubgoalChange> TrueChanges(const dataset::DemoInfo& demo, const planner::ParsedInstruction& parsed) {
  std::vector<SubgoalChange> out;
  for (const auto& t : demo.transitions) {
    if (!planner::IsActionable(parsed, {t.subject, t.relation_to, t.object})) continue;
    out.push_back({t.frame_end, {t.subject, t.object, relations::Code(t.relation_from), relations::Code(t.relation_to)}});
  }
  std::stable_sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.frame < b.frame; });
  return out;
}

bool SameSubgoal(const std::optional<policy::SubgoalSpec>& a, const std::optional<policy::SubgoalSpec>& b) {
  if (!a || !b) return !a && !b;
  return a->subject == b->subject && a->object == b->object && a->relation_to == b->relation_to;
}

struct DemoFrames {
  std::vector<dataset::Sample> samples;
  std::vector<std::vector<robots::CameraFrame>> views;
  std::vector<std::vector<std::vector<perception::InstanceView>>> instances;
};

}  // namespace

std::vector<std::optional<policy::SubgoalSpec>> SubgoalPerFrame(const std::vector<SubgoalChange>& changes,
                                                                int num_samples) {
  std::vector<std::optional<policy::SubgoalSpec>> out(num_samples);
  size_t c = 0;
  for (int f = 0; f < num_samples; ++f) {
    while (c < changes.size() && changes[c].frame < f) ++c;
    if (c < changes.size()) {
      out[f] = changes[c].spec;
    } else if (!changes.empty()) {
      out[f] = changes.back().spec;
    }
  }
  return out;
}

PolicyTrainingData LoadPolicyTrainingData(const policy::PolicyConfig& config, const std::vector<std::string>& files,
                                          int max_demos) {
  const auto& net = config.network;
  std::shared_ptr<relation::LtpPredictor> ltp;
  if (config.data.labels == "ltp") ltp = relation::LtpPredictor::Load(config::ResolveDataPath(config.data.ltp_checkpoint));
  std::unique_ptr<track::TrackPredictor> tracker;
  if (net.track_prior) {
    tracker = track::TrackPredictor::Load(config::ResolveDataPath(config.data.track_checkpoint));
    if (tracker->config().network.max_points != net.track_points ||
        tracker->config().network.horizon != net.track_horizon)
      throw std::runtime_error(config.data.track_checkpoint + ": the track predictor takes " +
                               std::to_string(tracker->config().network.max_points) + " points over " +
                               std::to_string(tracker->config().network.horizon) +
                               " steps; network.track_points / track_horizon say otherwise");
  }
  PolicyTrainingData data;
  int demo_id = 0;
  for (const std::string& file : files) {
    const dataset::DatasetReader reader(file);
    int used = 0, n_train = 0, n_val = 0, n_ltp = 0, skipped = 0;
    int anchors[2 * policy::kNumAnchors] = {};  // output: anchored: the labels' classes
    size_t examples_before = data.train.size() + data.val.size();
    std::vector<const dataset::DemoInfo*> demos;
    for (const auto& d : reader.demos()) {
      if (config.data.labels == "annotated_only" && !d.spec.annotated) continue;
      demos.push_back(&d);
    }
    if (max_demos > 0 && static_cast<int>(demos.size()) > max_demos) demos.resize(max_demos);
    for (size_t di = 0; di < demos.size(); ++di) {
      const dataset::DemoInfo& demo = *demos[di];
      const bool validation = di + config.data.validation_demos >= demos.size();
      if (demo.spec.embodiment != dataset::Embodiment::kRobot)
        throw std::runtime_error(file + ": /data/" + demo.name + " is not a robot demo (no actions to imitate)");
      const planner::ParsedInstruction parsed = planner::ParseInstruction(InstructionOf(reader, demo), Nouns(demo));
      const auto labels = LabelMapOf(demo);
      perception::PerceptionStandIn perception({}, demo.spec.seed);
      DemoFrames frames;
      frames.samples.resize(demo.num_samples);
      for (int t = 0; t < demo.num_samples; ++t) {
        reader.ReadSample(demo, t, &frames.samples[t]);
        if (!frames.samples[t].action)
          throw std::runtime_error(file + ": /data/" + demo.name + " frame " + std::to_string(t) + " has no action");
      }
      // Perception at the frames the examples and the checks read.
      frames.views.resize(demo.num_samples);
      frames.instances.resize(demo.num_samples);
      for (int t = 0; t < demo.num_samples; ++t) {
        if (t % config.data.stride != 0 && t % kCheckEvery != 0) continue;
        frames.views[t] = CameraFramesOf(demo, frames.samples[t]);
        for (const auto& f : frames.views[t]) frames.instances[t].push_back(perception.Perceive(f, labels));
      }
      std::vector<SubgoalChange> changes = TrueChanges(demo, parsed);
      if (!demo.spec.annotated) {
        // The relation predictor's accepted changes stand in for the labels.
        const auto truth = SubgoalPerFrame(changes, demo.num_samples);
        changes.clear();
        auto monitor = relation::MakeLtpMonitor(ltp, kFlagWindow);
        monitor->Reset();
        for (int t = 0; t < demo.num_samples; t += kCheckEvery) {
          const auto check = monitor->Check(frames.views[t], frames.instances[t], frames.samples[t].gripper_width_m);
          for (const auto& c : check.changes) {
            if (!planner::IsActionable(parsed, {c.subject, relations::Name(c.to), c.object})) continue;
            changes.push_back({t, {c.subject, c.object, c.from, c.to}});
          }
        }
        const auto from_ltp = SubgoalPerFrame(changes, demo.num_samples);
        for (int t = 0; t < demo.num_samples; ++t) {
          ++data.label_frames;
          data.label_frames_agree += SameSubgoal(truth[t], from_ltp[t]);
        }
        ++n_ltp;
      }
      const auto subgoal = SubgoalPerFrame(changes, demo.num_samples);
      // The examples: inputs, track priors (batched per demo), targets.
      std::vector<int> at;
      std::vector<track::TrackInput> track_in;
      for (int t = 0; t < demo.num_samples; t += config.data.stride) {
        if (!subgoal[t]) continue;
        at.push_back(t);
        if (!tracker) continue;
        track::TrackInput ti;
        for (int k = 0; k < track::kNumViews; ++k) {
          perception::Mask mx, my;
          policy::SubgoalMasks(frames.views[t][k], frames.instances[t][k], *subgoal[t], &mx, &my);
          ti.views[k] = policy::SeedTrackView(frames.views[t][k], mx, my, net.track_points);
        }
        ti.relation_from = subgoal[t]->relation_from;
        ti.relation_to = subgoal[t]->relation_to;
        track_in.push_back(std::move(ti));
      }
      std::vector<track::TrackOutput> track_out;
      if (tracker) {
        constexpr size_t kBatch = 32;
        for (size_t b0 = 0; b0 < track_in.size(); b0 += kBatch) {
          std::vector<const track::TrackInput*> batch;
          for (size_t i = b0; i < std::min(track_in.size(), b0 + kBatch); ++i) batch.push_back(&track_in[i]);
          for (auto& o : tracker->PredictBatch(batch)) track_out.push_back(std::move(o));
        }
      }
      // output: waypoint: each frame's target is the action at its next waypoint.
      // With grip classes, also whether the gripper acts at that waypoint.
      std::vector<int> next_waypoint;
      std::vector<bool> grip_at_frame;  // per waypoint frame
      if (net.output != "chunk") {
        std::vector<dataset::Action> actions;
        for (const auto& sample : frames.samples) actions.push_back(*sample.action);
        const std::vector<int> waypoints = WaypointFrames(actions);
        next_waypoint = NextWaypointPerFrame(waypoints, demo.num_samples);
        const std::vector<bool> grip = GripWaypoints(actions, waypoints);
        grip_at_frame.assign(static_cast<size_t>(demo.num_samples), false);
        for (size_t w = 0; w < waypoints.size(); ++w) grip_at_frame[static_cast<size_t>(waypoints[w])] = grip[w];
      }
      if (at.empty()) ++skipped;
      for (size_t i = 0; i < at.size(); ++i) {
        const int t = at[i];
        const dataset::Sample& s = frames.samples[t];
        robots::RobotState robot;
        robot.q = s.joint_pos_rad;
        robot.dq = s.joint_vel_radps;
        robot.base_T_tcp = s.base_T_tcp;
        robot.gripper_width_m = s.gripper_width_m;
        policy::PolicyExample ex;
        ex.demo = demo_id;
        ex.frame = t;
        ex.input = policy::BuildPolicyInput(frames.views[t], frames.instances[t], robot, *subgoal[t], net.image_px,
                                            tracker ? &track_in[i] : nullptr, tracker ? &track_out[i] : nullptr,
                                            net.object_estimates, net.y_estimate == "third_person");
        const int step = policy::StepSize(net);
        ex.target.resize(static_cast<size_t>(net.chunk) * step);
        for (int k = 0; k < net.chunk; ++k) {
          const int target_frame = next_waypoint.empty() ? std::min(t + k, demo.num_samples - 1) : next_waypoint[t];
          const dataset::Sample& a = frames.samples[target_frame];
          policy::PolicyAction target{a.action->base_T_tcp_target, a.action->gripper_width_m};
          float* out = &ex.target[static_cast<size_t>(k) * step];
          if (net.output == "anchored") {
            // x is held while the commanded opening is closed (the expert grasps with 0).
            const bool x_held = s.action->gripper_width_m < 1e-3;
            policy::EncodeAnchored(policy::AnchorsOf(s.base_T_tcp, ex.input.objects), target, x_held,
                                   config.data.anchor_radius_m, out, net.grip_classes,
                                   grip_at_frame[static_cast<size_t>(target_frame)]);
            ++anchors[static_cast<int>(out[0])];
          } else {
            policy::EncodeAction(s.base_T_tcp, target, out, net.output == "waypoint");
          }
        }
        // How far the estimate of x's centre is from its true pose (reported, never used).
        const auto& names = demo.spec.object_names;
        const auto it = std::find(names.begin(), names.end(), subgoal[t]->subject);
        if (ex.input.objects.size() >= 4 && ex.input.objects[0] > 0.5f && it != names.end()) {
          const Eigen::Vector3d estimate =
              s.base_T_tcp.translation() +
              Eigen::Vector3d(ex.input.objects[1], ex.input.objects[2], ex.input.objects[3]) / policy::kPositionScale;
          const Eigen::Vector3d truth = s.world_T_objects[static_cast<size_t>(it - names.begin())].translation();
          data.estimate_xy_error_m.push_back((estimate - truth).head<2>().norm());
          // The sides' yaw (modulo 90 degrees) against the object's: the angle of its x axis.
          const Eigen::Matrix3d R = s.world_T_objects[static_cast<size_t>(it - names.begin())].linear();
          const double true_yaw = policy::TcpYaw(R);
          const double yaw = ex.input.objects[6] + policy::TcpYaw(s.base_T_tcp.rotation());
          data.estimate_yaw_error_rad.push_back(std::abs(perception::FoldAngle(yaw - true_yaw, M_PI / 2)));
        }
        (validation ? data.val : data.train).push_back(std::move(ex));
      }
      (validation ? n_val : n_train)++;
      ++used;
      ++demo_id;
    }
    data.train_demos += n_train;
    data.val_demos += n_val;
    data.summary.push_back(file + ": " + std::to_string(used) + " demos (" + std::to_string(n_train) + " train, " +
                           std::to_string(n_val) + " validate; " + std::to_string(n_ltp) +
                           " labelled by the relation predictor), " +
                           std::to_string(data.train.size() + data.val.size() - examples_before) + " examples" +
                           (skipped ? ", " + std::to_string(skipped) + " demos without an actionable change" : "") +
                           (net.output == "anchored" ? "; labelled against the TCP " + std::to_string(anchors[0]) +
                                                           ", x " + std::to_string(anchors[1]) + ", y " +
                                                           std::to_string(anchors[2]) +
                                                           (net.grip_classes ? "; where the gripper acts: x " +
                                                                                   std::to_string(anchors[3]) + ", y " +
                                                                                   std::to_string(anchors[4])
                                                                             : std::string())
                                                     : std::string()));
  }
  return data;
}

}  // namespace tts::learn
