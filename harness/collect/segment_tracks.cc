#include "harness/collect/segment_tracks.h"

#include <stdexcept>

#include "common/vision/camera_model.h"
#include "common/vision/point_seeds.h"

namespace tts::collect {
namespace {

const dataset::ViewImages& View(const dataset::Sample& s, int view) {
  return view == 0 ? s.third_person : s.eye_in_hand;
}

const robots::Intrinsics& ViewK(const dataset::DemoSpec& spec, int view) {
  return view == 0 ? spec.third_person_K : spec.eye_in_hand_K;
}

int InstanceIndex(const dataset::DemoSpec& spec, const std::string& name) {
  for (size_t i = 0; i < spec.instances.size(); ++i)
    if (spec.instances[i].name == name) return static_cast<int>(i);
  throw std::out_of_range("no instance \"" + name + "\" in the demo");
}

dataset::ViewTracks ToViewTracks(const vision::Tracks& gt, const vision::Tracks& lk) {
  dataset::ViewTracks v;
  v.frames = gt.frames;
  v.points = gt.points;
  v.instance = gt.instance;
  v.gt_uv = gt.uv;
  v.gt_visible = gt.flag;
  v.lk_uv = lk.uv;
  v.lk_tracked = lk.flag;
  return v;
}

}  // namespace

vision::Mask InstanceMask(const RecordedEpisode& episode, int view, int t, int instance, double part_box_margin_m) {
  const dataset::ViewImages& img = View(episode.samples.at(static_cast<size_t>(t)), view);
  const uint16_t id = episode.spec.instances.at(static_cast<size_t>(instance)).seg_id;
  const auto& part = episode.instance_geometry.at(static_cast<size_t>(instance)).part_box;
  const Eigen::Isometry3d object_T_world =
      episode.instance_poses[static_cast<size_t>(t)][static_cast<size_t>(instance)].inverse();
  const robots::Intrinsics& K = ViewK(episode.spec, view);
  vision::Mask mask(img.segmentation.width, img.segmentation.height);
  for (int v = 0; v < mask.height; ++v) {
    for (int u = 0; u < mask.width; ++u) {
      if (img.segmentation.at(u, v) != id) continue;
      if (part) {
        const float z = img.depth_m.at(u, v);
        if (z <= 0) continue;
        const Eigen::Vector3d p = object_T_world * vision::Unproject(K, img.world_T_cam, {u + 0.5, v + 0.5}, z);
        const Eigen::Vector3d m = Eigen::Vector3d::Constant(part_box_margin_m);
        if ((p.array() < (part->min - m).array()).any() || (p.array() > (part->max + m).array()).any()) continue;
      }
      mask.at(u, v) = 1;
    }
  }
  return mask;
}

std::vector<dataset::SegmentTracks> ComputeSegmentTracks(const RecordedEpisode& episode,
                                                         const std::vector<dataset::Transition>& transitions,
                                                         const TrackOptions& options,
                                                         vision::TrackErrorAccumulator* error) {
  std::vector<dataset::SegmentTracks> out;
  const dataset::DemoSpec& spec = episode.spec;
  for (size_t m = 0; m < transitions.size(); ++m) {
    const dataset::Transition& tr = transitions[m];
    const int x = InstanceIndex(spec, tr.subject), y = InstanceIndex(spec, tr.object);
    dataset::SegmentTracks st;
    st.transition = static_cast<int>(m);
    for (int view = 0; view < 2; ++view) {
      const vision::Mask mx = InstanceMask(episode, view, tr.frame_start, x, options.part_box_margin_m);
      const vision::Mask my = InstanceMask(episode, view, tr.frame_start, y, options.part_box_margin_m);
      const std::vector<vision::SeedPoint> seeds = vision::SeedPoints(mx, my, options.points_per_instance);
      std::vector<vision::GtFrame> gt_frames;
      std::vector<const robots::RgbImage*> rgb;
      for (int t = tr.frame_start; t <= tr.frame_end; ++t) {
        const dataset::ViewImages& img = View(episode.samples[static_cast<size_t>(t)], view);
        const auto& poses = episode.instance_poses[static_cast<size_t>(t)];
        gt_frames.push_back({&img.depth_m, ViewK(spec, view), img.world_T_cam, poses[static_cast<size_t>(x)],
                             poses[static_cast<size_t>(y)]});
        rgb.push_back(&img.rgb);
      }
      const vision::Tracks gt = vision::GroundTruthTracks(seeds, gt_frames, options.ground_truth);
      const vision::Tracks lk = vision::TrackLucasKanade(rgb, seeds, options.lucas_kanade);
      if (error != nullptr) error->Add(gt, lk);
      (view == 0 ? st.third_person : st.eye_in_hand) = ToViewTracks(gt, lk);
    }
    out.push_back(std::move(st));
  }
  return out;
}

}  // namespace tts::collect
