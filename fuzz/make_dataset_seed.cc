// Writes the seeds of the dataset fuzzer (fuzz/corpus/dataset/) as DatasetWriter writes them:
// empty.h5 (no demos: the small file where most mutations land on the structure) and
// two_demos.h5, as small as it gets while holding every part the reader reads: a robot demo
// (actions) with a transition and its point tracks, and a human demo without tracks.
//
//   make_dataset_seed OUT_DIR

#include <cstdio>
#include <string>

#include "harness/dataset/dataset_writer.h"

namespace {

using namespace tts::dataset;

constexpr int kW = 4, kH = 3, kFrames = 3;

DemoSpec Spec(Embodiment embodiment) {
  DemoSpec s;
  s.scenario = "ss_seen";
  s.seed = 1000;
  s.embodiment = embodiment;
  s.annotated = embodiment == Embodiment::kRobot;
  s.width = kW;
  s.height = kH;
  s.object_names = {"red_block", "blue_block"};
  s.relation_pairs = {{"red_block", "blue_block"}};
  s.relation_vocabulary = {"none", "on"};
  s.instances = {{"red_block", 3}, {"blue_block", 4}};
  s.third_person_K = {kW, kH, 4.0, 4.0, 2.0, 1.5};
  s.eye_in_hand_K = {kW, kH, 3.0, 3.0, 2.0, 1.5};
  return s;
}

Sample Frame(const DemoSpec& spec, int t) {
  Sample s;
  for (ViewImages* v : {&s.third_person, &s.eye_in_hand}) {
    v->rgb = tts::robots::RgbImage(kW, kH);
    v->depth_m = tts::robots::DepthImage(kW, kH);
    v->segmentation = tts::robots::SegmentationImage(kW, kH);
    for (int y = 0; y < kH; ++y) {
      for (int x = 0; x < kW; ++x) {
        for (int c = 0; c < 3; ++c) v->rgb.at(x, y, c) = static_cast<uint8_t>(40 * x + 20 * y + c + t);
        v->depth_m.at(x, y) = 0.5f + 0.01f * static_cast<float>(x + t);
        v->segmentation.at(x, y) = static_cast<uint16_t>(x < 2 ? 3 : 4);
      }
    }
  }
  s.gripper_width_m = 0.08 - 0.01 * t;
  if (spec.embodiment == Embodiment::kRobot) s.action = Action{s.base_T_tcp, 0.04};
  s.world_T_objects.assign(spec.object_names.size(), Eigen::Isometry3d::Identity());
  s.relations = {t == kFrames - 1 ? 1 : 0};
  return s;
}

ViewTracks Tracks(int frames) {
  ViewTracks v;
  v.frames = frames;
  v.points = 2;
  v.instance = {0, 1};
  for (int i = 0; i < frames * v.points; ++i) {
    v.gt_uv.insert(v.gt_uv.end(), {1.5f + 0.1f * static_cast<float>(i), 1.0f});
    v.lk_uv.insert(v.lk_uv.end(), {1.5f + 0.1f * static_cast<float>(i), 1.1f});
    v.gt_visible.push_back(1);
    v.lk_tracked.push_back(static_cast<uint8_t>(i % 2));
  }
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_dataset_seed OUT_DIR\n");
    return 2;
  }
  const std::string dir = argv[1];
  DatasetWriter(dir + "/empty.h5", "{}").Close();
  DatasetWriter writer(dir + "/two_demos.h5", R"({"scenario":"ss_seen"})");
  for (Embodiment e : {Embodiment::kRobot, Embodiment::kHuman}) {
    const DemoSpec spec = Spec(e);
    writer.BeginDemo(spec);
    for (int t = 0; t < kFrames; ++t) writer.AppendFrame(Frame(spec, t));
    if (e == Embodiment::kRobot) {
      SegmentTracks st;
      st.transition = 0;
      st.third_person = Tracks(2);
      st.eye_in_hand = Tracks(2);
      writer.EndDemo({{1, 2, "red_block", "none", "on", "blue_block"}}, {st});
    } else {
      writer.EndDemo({});
    }
  }
  writer.SetDataAttr("attempts", 2);
  writer.Close();
  return 0;
}
